namespace UnityEngine.UIElements
{
    public class ChangeEvent<T> : EventBase<ChangeEvent<T>>
    {
        public T newValue { get => throw new System.NotImplementedException(); protected set => throw new System.NotImplementedException(); }
    }
}
