namespace TemporalIK.Core.PostProcessing
{
    /// <summary>Which part of the body the post-processing drives.</summary>
    public enum BodyMode
    {
        /// <summary>The whole body: feet are grounded when that stage is on.</summary>
        FullBody = 0,

        /// <summary>
        /// Seated or upper-body-only use: no grounding, the legs are left as they come (the app poses them, for example
        /// with a sitting animation), and the head's position is corrected by bending the spine before moving the hips.
        /// </summary>
        UpperBody = 1,
    }
}
