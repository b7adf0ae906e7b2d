using System.Collections.Generic;
using System.Numerics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tests.Tracking
{
    /// <summary>
    /// The shared fixture of the recording format: a few samples, as a live source delivers them and as a HID tracker
    /// reports them (values exact in float32, rotations unit quaternions whose normalisation changes no bit; the last
    /// sample is the lost one a HID reader adds when its device goes away), a header, and the exact text every writer
    /// of recordings must produce from them.
    /// </summary>
    public static class RecordingFixture
    {
        /// <summary>Time of the lost sample after the last report.</summary>
        public const double LostTime = 10.5;

        /// <summary>The reported samples (without the final lost one).</summary>
        public static List<TrackerFrame> Reported()
        {
            var half = new Quaternion(0.5f, 0.5f, 0.5f, 0.5f);
            var quarter = new Quaternion(0.5f, -0.5f, 0.5f, -0.5f);
            var frames = new List<TrackerFrame>();
            for (int i = 0; i < 4; i++)
                frames.Add(new TrackerFrame
                {
                    Time = 10 + i * 0.125,
                    Head = new TrackerPose(new Vector3(0.25f * i, 1.625f, -0.5f),
                        i % 2 == 0 ? Quaternion.Identity : half),
                    LeftHand = new TrackerPose(new Vector3(-0.375f, 1.125f + 0.0625f * i, 0.25f), quarter),
                    RightHand = new TrackerPose(new Vector3(0.375f, 1.25f, 0.125f * i), new Quaternion(0, 1, 0, 0)),
                });
            return frames;
        }

        /// <summary>Every sample a recorder receives: the reported ones, then the lost one.</summary>
        public static List<TrackerFrame> Samples()
        {
            var frames = Reported();
            var lost = new TrackerPose(Vector3.Zero, Quaternion.Identity, false);
            frames.Add(new TrackerFrame { Time = LostTime, Head = lost, LeftHand = lost, RightHand = lost });
            return frames;
        }

        /// <summary>The header both recorders are given.</summary>
        public static TrackerRecordingHeader Header() => new TrackerRecordingHeader
        {
            Take = "fixture: squat, then \"wave\"",
            StartedAt = "2026-05-01T10:00:00Z",
            DisplayRate = 8,
            ModelRate = 50,
            Head = new RecordedDevice { Name = "test headset", Tracking = "finite values" },
            LeftHand = new RecordedDevice { Name = "test left" },
            RightHand = new RecordedDevice { Name = "test right" },
            Calibration = new RecordedCalibration(1.625f, 1.5f, new DeviceOffsets
            {
                Head = new DeviceOffset(new Vector3(0, 0.0625f, 0.125f), Quaternion.Identity),
                LeftHand = new DeviceOffset(new Vector3(-0.0625f, 0, 0), new Quaternion(0, 0, 1, 0)),
            }, "2026-05-01T09:58:00Z"),
        };

        /// <summary>What every writer writes from <see cref="Samples"/> and <see cref="Header"/>.</summary>
        public const string Expected =
            "# temporalik-recording 1\n" +
            "# {\n" +
            "#   \"take\": \"fixture: squat, then \\\"wave\\\"\",\n" +
            "#   \"startedAt\": \"2026-05-01T10:00:00Z\",\n" +
            "#   \"displayRate\": 8,\n" +
            "#   \"modelRate\": 50,\n" +
            "#   \"devices\": {\n" +
            "#     \"head\": {\n" +
            "#       \"name\": \"test headset\",\n" +
            "#       \"tracking\": \"finite values\"\n" +
            "#     },\n" +
            "#     \"leftHand\": {\n" +
            "#       \"name\": \"test left\"\n" +
            "#     },\n" +
            "#     \"rightHand\": {\n" +
            "#       \"name\": \"test right\"\n" +
            "#     }\n" +
            "#   },\n" +
            "#   \"calibration\": {\n" +
            "#     \"bodySize\": 1.625,\n" +
            "#     \"armSpan\": 1.5,\n" +
            "#     \"capturedAt\": \"2026-05-01T09:58:00Z\",\n" +
            "#     \"deviceOffsets\": {\n" +
            "#       \"head\": {\n" +
            "#         \"position\": [0, 0.0625, 0.125],\n" +
            "#         \"rotation\": [0, 0, 0, 1]\n" +
            "#       },\n" +
            "#       \"leftHand\": {\n" +
            "#         \"position\": [-0.0625, 0, 0],\n" +
            "#         \"rotation\": [0, 0, 1, 0]\n" +
            "#       },\n" +
            "#       \"rightHand\": {\n" +
            "#         \"position\": [0, 0, 0],\n" +
            "#         \"rotation\": [0, 0, 0, 1]\n" +
            "#       }\n" +
            "#     }\n" +
            "#   }\n" +
            "# }\n" +
            "time,head_px,head_py,head_pz,head_qx,head_qy,head_qz,head_qw,left_px,left_py,left_pz,left_qx," +
            "left_qy,left_qz,left_qw,right_px,right_py,right_pz,right_qx,right_qy,right_qz,right_qw," +
            "head_tracked,left_tracked,right_tracked\n" +
            "10,0,1.625,-0.5,0,0,0,1,-0.375,1.125,0.25,0.5,-0.5,0.5,-0.5,0.375,1.25,0,0,1,0,0,1,1,1\n" +
            "10.125,0.25,1.625,-0.5,0.5,0.5,0.5,0.5,-0.375,1.1875,0.25,0.5,-0.5," +
            "0.5,-0.5,0.375,1.25,0.125,0,1,0,0,1,1,1\n" +
            "10.25,0.5,1.625,-0.5,0,0,0,1,-0.375,1.25,0.25,0.5,-0.5,0.5,-0.5,0.375,1.25,0.25,0,1,0,0,1,1,1\n" +
            "10.375,0.75,1.625,-0.5,0.5,0.5,0.5,0.5,-0.375,1.3125,0.25,0.5,-0.5," +
            "0.5,-0.5,0.375,1.25,0.375,0,1,0,0,1,1,1\n" +
            "10.5,0,0,0,0,0,0,1,0,0,0,0,0,0,1,0,0,0,0,0,0,1,0,0,0\n";
    }
}
