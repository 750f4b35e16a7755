namespace UnityEngine.UIElements
{
    public class Foldout : BindableElement, INotifyValueChanged<bool>
    {
        public Foldout() => throw new System.NotImplementedException();
        public string text { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public bool value { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public void SetValueWithoutNotify(bool newValue) => throw new System.NotImplementedException();
    }
}
