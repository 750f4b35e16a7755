using System;

namespace UnityEngine
{
    // Stub of UnityEngine.PropertyAttribute, TooltipAttribute's base (UnityCsReference 2022.3, Runtime/Export/PropertyDrawer/PropertyAttribute.cs).
    [AttributeUsage(AttributeTargets.Field, Inherited = true, AllowMultiple = false)]
    public abstract class PropertyAttribute : Attribute
    {
    }
}
