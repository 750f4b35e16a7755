namespace UnityEngine.UIElements
{
    public class Label : TextElement
    {
        public Label() => throw new System.NotImplementedException();
        public Label(string text) => throw new System.NotImplementedException();
    }
}
