namespace UnityEngine.UIElements
{
    public abstract class PointerEventBase<T> : EventBase<T> where T : PointerEventBase<T>, new()
    {
    }
}
