// Declarations of the UnityEngine.AnimationModule members the package calls (Unity 2022.3). HumanBodyBones keeps
// Unity's declaration order, which is not value order: UpperChest (54) comes right after Chest (8).
namespace UnityEngine
{
    public class Animator : Behaviour
    {
        public bool isHuman => throw null;

        public Avatar avatar { get => throw null; set => throw null; }

        public Transform GetBoneTransform(HumanBodyBones humanBoneId) => throw null;
    }

    public class Avatar : Object
    {
        Avatar()
        {
        }

        public bool isValid => throw null;

        public bool isHuman => throw null;
    }

    public enum HumanBodyBones
    {
        Hips = 0,
        LeftUpperLeg = 1,
        RightUpperLeg = 2,
        LeftLowerLeg = 3,
        RightLowerLeg = 4,
        LeftFoot = 5,
        RightFoot = 6,
        Spine = 7,
        Chest = 8,
        UpperChest = 54,
        Neck = 9,
        Head = 10,
        LeftShoulder = 11,
        RightShoulder = 12,
        LeftUpperArm = 13,
        RightUpperArm = 14,
        LeftLowerArm = 15,
        RightLowerArm = 16,
        LeftHand = 17,
        RightHand = 18,
        LeftToes = 19,
        RightToes = 20,
    }

    public class AvatarBuilder
    {
        public static Avatar BuildHumanAvatar(GameObject go, HumanDescription humanDescription) => throw null;
    }

    public struct HumanDescription
    {
        public HumanBone[] human;

        public SkeletonBone[] skeleton;
    }

    public struct HumanBone
    {
        public HumanLimit limit;

        public string boneName { get => throw null; set => throw null; }

        public string humanName { get => throw null; set => throw null; }
    }

    public struct SkeletonBone
    {
        public string name;

        public Vector3 position;

        public Quaternion rotation;

        public Vector3 scale;
    }

    public struct HumanLimit
    {
        public bool useDefaultValues { get => throw null; set => throw null; }
    }

    public class Motion : Object
    {
        internal Motion()
        {
        }
    }

    public sealed class AnimationClip : Motion
    {
        public AnimationClip()
        {
        }

        public float frameRate { get => throw null; set => throw null; }

        public void EnsureQuaternionContinuity() => throw null;
    }

    public class AnimationCurve
    {
        public AnimationCurve(params Keyframe[] keys) => throw null;
    }

    public struct Keyframe
    {
        public Keyframe(float time, float value, float inTangent, float outTangent) => throw null;
    }
}
