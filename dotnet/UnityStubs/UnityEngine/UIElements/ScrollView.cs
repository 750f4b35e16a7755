namespace UnityEngine.UIElements
{
    public class ScrollView : VisualElement
    {
        public ScrollView() => throw new System.NotImplementedException();
    }
}
