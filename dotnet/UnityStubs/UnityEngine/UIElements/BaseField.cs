namespace UnityEngine.UIElements
{
    public abstract class BaseField<TValueType> : BindableElement, INotifyValueChanged<TValueType>
    {
        internal BaseField(string label) => throw new System.NotImplementedException();
        public virtual TValueType value { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public virtual void SetValueWithoutNotify(TValueType newValue) => throw new System.NotImplementedException();
    }
}
