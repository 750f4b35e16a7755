namespace UnityEngine.UIElements
{
    public class TextElement : BindableElement
    {
        public virtual string text { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
    }
}
