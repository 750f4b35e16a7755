using UnityEngine;

namespace UnityEditor
{
    public class EditorUtility
    {
        public static void SetCameraAnimateMaterials(Camera camera, bool animate) => throw new System.NotImplementedException();
        public static void SetCameraAnimateMaterialsTime(Camera camera, float time) => throw new System.NotImplementedException();
        public static GameObject CreateGameObjectWithHideFlags(string name, HideFlags flags, params System.Type[] components) => throw new System.NotImplementedException();
    }
}
