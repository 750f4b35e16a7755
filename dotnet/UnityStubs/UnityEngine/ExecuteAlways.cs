using System;

namespace UnityEngine
{
    // Stub of UnityEngine.ExecuteAlways (UnityCsReference 2022.3, Runtime/Export/Scripting/Attributes.cs).
    public sealed class ExecuteAlways : Attribute
    {
    }
}
