using UnityEditor.AssetImporters;
using UnityEngine;

namespace UnityEditor
{
    public class AssetImporter : Object
    {
        public static ImportLog GetImportLog(string path) => throw new System.NotImplementedException();
    }
}
