namespace UnityEngine.UIElements
{
    public class Image : VisualElement
    {
        public Image() => throw new System.NotImplementedException();
        public Texture image { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public ScaleMode scaleMode { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
    }
}
