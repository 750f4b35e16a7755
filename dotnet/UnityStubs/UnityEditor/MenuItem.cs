namespace UnityEditor
{
    [System.AttributeUsage(System.AttributeTargets.Method, AllowMultiple = true)]
    public sealed class MenuItem : System.Attribute
    {
        public MenuItem(string itemName, bool isValidateFunction) => throw new System.NotImplementedException();
        public MenuItem(string itemName, bool isValidateFunction, int priority) => throw new System.NotImplementedException();
    }
}
