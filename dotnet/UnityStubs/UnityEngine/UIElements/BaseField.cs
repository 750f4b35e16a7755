namespace UnityEngine.UIElements
{
    public abstract class BaseField<TValueType> : BindableElement, INotifyValueChanged<TValueType>
    {
        public virtual TValueType value { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public virtual void SetValueWithoutNotify(TValueType newValue) => throw new System.NotImplementedException();
    }
}
