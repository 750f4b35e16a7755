namespace UnityEngine.UIElements
{
    public class ContextualMenuPopulateEvent : MouseEventBase<ContextualMenuPopulateEvent>
    {
        public DropdownMenu menu => throw new System.NotImplementedException();
    }
}
