namespace UnityEngine.UIElements
{
    public class Toggle : BaseBoolField
    {
        public Toggle() : base(null) => throw new System.NotImplementedException();
        public Toggle(string label) : base(label) => throw new System.NotImplementedException();
    }
}
