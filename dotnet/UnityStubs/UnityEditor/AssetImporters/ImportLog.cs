using UnityEngine;

namespace UnityEditor.AssetImporters
{
    public sealed class ImportLog : Object
    {
        public ImportLogEntry[] logEntries => throw new System.NotImplementedException();

        public struct ImportLogEntry
        {
            public string message;
            public ImportLogFlags flags;
            public int line;
            public string file;
        }
    }
}
