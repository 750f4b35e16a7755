namespace UnityEngine.UIElements
{
    public class DropdownMenuAction : DropdownMenuItem
    {
        internal DropdownMenuAction() => throw new System.NotImplementedException();

        [System.Flags]
        public enum Status
        {
            Normal = 1,
            Disabled = 2,
            Checked = 4,
        }
    }
}
