namespace UnityEngine.UIElements
{
    public class ContextualMenuManipulator : MouseManipulator
    {
        public ContextualMenuManipulator(System.Action<ContextualMenuPopulateEvent> menuBuilder) => throw new System.NotImplementedException();
    }
}
