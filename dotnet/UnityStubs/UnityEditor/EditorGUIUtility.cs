using UnityEngine;

namespace UnityEditor
{
    public class EditorGUIUtility
    {
        public static void PingObject(Object obj) => throw new System.NotImplementedException();
    }
}
