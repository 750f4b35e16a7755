namespace UnityEngine.UIElements
{
    public class Button : TextElement
    {
        public Button(System.Action clickEvent) => throw new System.NotImplementedException();
    }
}
