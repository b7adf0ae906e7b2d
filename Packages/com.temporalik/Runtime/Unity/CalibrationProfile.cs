using System;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Tracking;
using UnityEngine;
using UnityEngine.Serialization;

namespace TemporalIK.Unity
{
    /// <summary>
    /// A saved calibration of one user: device-to-joint offsets, standing head height and arm span. Made by the
    /// calibration window (Window ▸ Temporal IK ▸ Calibration) or at run time with <see cref="Store"/>.
    /// </summary>
    [CreateAssetMenu(menuName = "Temporal IK/Calibration Profile", fileName = "CalibrationProfile")]
    [HelpURL(HelpUrls.Calibration)]
    public sealed class CalibrationProfile : ScriptableObject
    {
        [SerializeField, FormerlySerializedAs("m_Height"), Tooltip("Body size: standing head height (Head joint " +
            "above the floor), metres.")]
        float m_BodySize = 1.6f;

        [SerializeField, Tooltip("Wrist-to-wrist distance in the T-pose, metres (0: unknown). Models that take body " +
            "proportions use it.")]
        float m_ArmSpan;

        [SerializeField, Tooltip("Height of the hips joint above the floor standing, metres (0: unknown, the model's " +
            "typical proportion). The T-pose does not show it; enter it to tell the model about long or short legs.")]
        float m_HipHeight;

        // Each device's offset is stored as measured, the joint's placement on its device (DeviceOffset.Inverse).
        [SerializeField] Vector3 m_HeadPosition;
        [SerializeField] Quaternion m_HeadRotation = Quaternion.identity;
        [SerializeField] Vector3 m_LeftHandPosition;
        [SerializeField] Quaternion m_LeftHandRotation = Quaternion.identity;
        [SerializeField] Vector3 m_RightHandPosition;
        [SerializeField] Quaternion m_RightHandRotation = Quaternion.identity;

        [SerializeField, Tooltip("Which devices and plug-in the offsets were measured with; offsets differ between " +
            "plug-ins.")]
        string m_Devices = "";

        [SerializeField, Tooltip("When the T-pose was captured (UTC, ISO 8601).")]
        string m_CapturedAt = "";

        /// <summary>Body size: standing head height, metres (0.5 to 3).</summary>
        public float BodySize
        {
            get => m_BodySize;
            set
            {
                if (!Core.Features.BodySize.IsPlausible(value))
                    throw new ArgumentOutOfRangeException(nameof(value), value,
                        "standing head height must be between 0.5 and 3 metres");
                m_BodySize = value;
            }
        }

        /// <summary>Wrist-to-wrist distance in the T-pose, metres.</summary>
        public float ArmSpan => m_ArmSpan;

        /// <summary>Height of the hips joint above the floor standing, metres, or 0 where not known.</summary>
        public float HipHeight
        {
            get => m_HipHeight;
            set
            {
                if (!(value >= 0 && value < m_BodySize))
                    throw new ArgumentOutOfRangeException(nameof(value), value,
                        "hip height must be 0 (unknown) or a positive height below the head's, metres");
                m_HipHeight = value;
            }
        }

        /// <summary>The devices and plug-in the offsets were measured with.</summary>
        public string Devices => m_Devices;

        /// <summary>When the T-pose was captured (UTC, ISO 8601), or empty.</summary>
        public string CapturedAt => m_CapturedAt;

        /// <summary>
        /// Whether a T-pose has been stored (otherwise the offsets are zero and only the height is set).
        /// </summary>
        public bool IsCalibrated => m_CapturedAt.Length > 0;

        /// <summary>
        /// The calibration for the runtime; allocates, call it when the profile changes, not per frame.
        /// </summary>
        public BodyCalibration ToBodyCalibration() => new BodyCalibration(
            Offset(m_HeadPosition, m_HeadRotation),
            Offset(m_LeftHandPosition, m_LeftHandRotation),
            Offset(m_RightHandPosition, m_RightHandRotation),
            m_BodySize,
            Mathf.Max(0f, m_ArmSpan),
            Mathf.Max(0f, m_HipHeight));

        /// <summary>Stores a calibration, with a note on the devices it was measured with.</summary>
        public void Store(BodyCalibration calibration, string devices)
        {
            if (calibration == null) throw new ArgumentNullException(nameof(calibration));
            m_BodySize = calibration.BodySize;
            m_ArmSpan = calibration.ArmSpan;
            if (calibration.HipHeight > 0) m_HipHeight = calibration.HipHeight;
            Save(calibration.Head, out m_HeadPosition, out m_HeadRotation);
            Save(calibration.LeftHand, out m_LeftHandPosition, out m_LeftHandRotation);
            Save(calibration.RightHand, out m_RightHandPosition, out m_RightHandRotation);
            m_Devices = devices ?? "";
            m_CapturedAt = DateTime.UtcNow.ToString("yyyy-MM-dd'T'HH:mm:ss'Z'",
                System.Globalization.CultureInfo.InvariantCulture);
        }

        static DeviceOffset Offset(Vector3 position, Quaternion rotation)
        {
            var q = rotation.ToNumerics();
            // A freshly created asset may hold a zero quaternion; treat it as no rotation.
            q = q.LengthSquared() > 1e-6f ? System.Numerics.Quaternion.Normalize(q)
                : System.Numerics.Quaternion.Identity;
            return new DeviceOffset(position.ToNumerics(), q).Inverse;
        }

        static void Save(DeviceOffset offset, out Vector3 position, out Quaternion rotation)
        {
            var jointOnDevice = offset.Inverse;
            position = jointOnDevice.Position.ToUnity();
            rotation = jointOnDevice.Rotation.ToUnity();
        }
    }
}
