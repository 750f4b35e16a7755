namespace UnityEngine.UIElements
{
    public static class VisualElementExtensions
    {
        public static void AddManipulator(this VisualElement ele, IManipulator manipulator) => throw new System.NotImplementedException();
    }
}
