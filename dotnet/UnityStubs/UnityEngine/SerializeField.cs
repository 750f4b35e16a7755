using System;

namespace UnityEngine
{
    // Stub of UnityEngine.SerializeField (UnityCsReference 2022.3, Runtime/Export/Serialization/Serialization.cs).
    public sealed partial class SerializeField : Attribute
    {
    }
}
