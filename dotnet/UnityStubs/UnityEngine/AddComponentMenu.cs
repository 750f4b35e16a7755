using System;

namespace UnityEngine
{
    // Stub of UnityEngine.AddComponentMenu (UnityCsReference 2022.3, Runtime/Export/Scripting/Attributes.cs).
    public sealed class AddComponentMenu : Attribute
    {
        public AddComponentMenu(string menuName) { }
    }
}
