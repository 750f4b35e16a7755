namespace UnityEngine.UIElements
{
    public abstract class MouseEventBase<T> : EventBase<T> where T : MouseEventBase<T>, new()
    {
    }
}
