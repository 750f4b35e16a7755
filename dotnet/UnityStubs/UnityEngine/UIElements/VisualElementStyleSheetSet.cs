namespace UnityEngine.UIElements
{
    public struct VisualElementStyleSheetSet
    {
        public void Add(StyleSheet styleSheet) => throw new System.NotImplementedException();
    }
}
