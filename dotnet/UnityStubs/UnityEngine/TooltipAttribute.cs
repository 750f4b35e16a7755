using System;

namespace UnityEngine
{
    // Stub of UnityEngine.TooltipAttribute (UnityCsReference 2022.3, Runtime/Export/PropertyDrawer/PropertyAttribute.cs).
    [AttributeUsage(AttributeTargets.All, Inherited = true, AllowMultiple = false)]
    public class TooltipAttribute : PropertyAttribute
    {
        public TooltipAttribute(string tooltip) { }
    }
}
