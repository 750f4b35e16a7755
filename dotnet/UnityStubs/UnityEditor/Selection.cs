using UnityEngine;

namespace UnityEditor
{
    public sealed class Selection
    {
        public static Object[] objects { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public static string[] assetGUIDs => throw new System.NotImplementedException();
    }
}
