namespace UnityEngine.UIElements
{
    public class Toggle : BaseBoolField
    {
        public Toggle() => throw new System.NotImplementedException();
        public Toggle(string label) => throw new System.NotImplementedException();
    }
}
