using System.Globalization;
using System.IO;
using System.Numerics;
using System.Text;
using TemporalIK.Core.Calibration;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// Writes a calibration as the Unity asset the Temporal IK Driver loads (a <c>CalibrationProfile</c>
    /// ScriptableObject, text serialisation): body size, arm span, hip height and each device's offset, stored as the
    /// profile
    /// stores them (the joint's placement on its device, <c>DeviceOffset.Inverse</c>). Drop it into a project's Assets
    /// folder and assign it to the driver.
    /// </summary>
    public static class CalibrationProfileAsset
    {
        /// <summary>The GUID of CalibrationProfile.cs in the package (its .meta file), which the asset names.</summary>
        public const string ScriptGuid = "5bed875fb7ae4d50bde42f44c4e5c52e";

        /// <summary>The asset text; <paramref name="name"/> is the asset's name (its file name without
        /// .asset).</summary>
        public static string Text(BodyCalibration calibration, string name, string devices, string capturedAt)
        {
            var sb = new StringBuilder();
            sb.Append("%YAML 1.1\n%TAG !u! tag:unity3d.com,2011:\n--- !u!114 &11400000\nMonoBehaviour:\n");
            sb.Append("  m_ObjectHideFlags: 0\n  m_CorrespondingSourceObject: {fileID: 0}\n");
            sb.Append("  m_PrefabInstance: {fileID: 0}\n  m_PrefabAsset: {fileID: 0}\n  m_GameObject: {fileID: 0}\n");
            sb.Append("  m_Enabled: 1\n  m_EditorHideFlags: 0\n");
            sb.Append("  m_Script: {fileID: 11500000, guid: ").Append(ScriptGuid).Append(", type: 3}\n");
            sb.Append("  m_Name: ").Append(name).Append('\n');
            sb.Append("  m_EditorClassIdentifier: \n");
            sb.Append("  m_BodySize: ").Append(Number(calibration.BodySize)).Append('\n');
            sb.Append("  m_ArmSpan: ").Append(Number(calibration.ArmSpan)).Append('\n');
            sb.Append("  m_HipHeight: ").Append(Number(calibration.HipHeight)).Append('\n');
            Offset(sb, "Head", calibration.Head.Inverse);
            Offset(sb, "LeftHand", calibration.LeftHand.Inverse);
            Offset(sb, "RightHand", calibration.RightHand.Inverse);
            sb.Append("  m_Devices: ").Append(Quoted(devices ?? "")).Append('\n');
            sb.Append("  m_CapturedAt: ").Append(Quoted(capturedAt ?? "")).Append('\n');
            return sb.ToString();
        }

        /// <summary>Writes the asset to <paramref name="path"/> (its name is the file's name).</summary>
        public static void Write(string path, BodyCalibration calibration, string devices, string capturedAt)
        {
            var folder = Path.GetDirectoryName(Path.GetFullPath(path));
            if (!string.IsNullOrEmpty(folder)) Directory.CreateDirectory(folder);
            File.WriteAllText(path, Text(calibration, Path.GetFileNameWithoutExtension(path), devices, capturedAt),
                new UTF8Encoding(false));
        }

        static void Offset(StringBuilder sb, string device, Core.Tracking.DeviceOffset jointOnDevice)
        {
            Vector3 p = jointOnDevice.Position;
            Quaternion q = jointOnDevice.Rotation;
            sb.Append("  m_").Append(device).Append("Position: {x: ").Append(Number(p.X)).Append(", y: ")
                .Append(Number(p.Y)).Append(", z: ").Append(Number(p.Z)).Append("}\n");
            sb.Append("  m_").Append(device).Append("Rotation: {x: ").Append(Number(q.X)).Append(", y: ")
                .Append(Number(q.Y)).Append(", z: ").Append(Number(q.Z)).Append(", w: ").Append(Number(q.W))
                .Append("}\n");
        }

        static string Number(float value) => value.ToString("R", CultureInfo.InvariantCulture);

        // YAML double-quoted scalar.
        static string Quoted(string text) => "\"" + text.Replace("\\", "\\\\").Replace("\"", "\\\"") + "\"";
    }
}
