using UnityEngine;

namespace UnityEditor
{
    public sealed class EditorGUIUtility : GUIUtility
    {
        public static float pixelsPerPoint => throw new System.NotImplementedException();
        public static void PingObject(Object obj) => throw new System.NotImplementedException();
    }
}
