// Declarations of the UnityEngine.IMGUIModule members the editor code calls (Unity 2022.3).
namespace UnityEngine
{
    public class GUILayout
    {
        public static bool Button(string text, params GUILayoutOption[] options) => throw null;
    }

    /// <summary>Named by the listed signatures (params GUILayoutOption[]); opaque here.</summary>
    public sealed class GUILayoutOption
    {
        GUILayoutOption()
        {
        }
    }
}
