namespace UnityEngine.UIElements
{
    public class DropdownMenu
    {
        public void AppendAction(string actionName, System.Action<DropdownMenuAction> action, System.Func<DropdownMenuAction, DropdownMenuAction.Status> actionStatusCallback, object userData = null) => throw new System.NotImplementedException();
    }
}
