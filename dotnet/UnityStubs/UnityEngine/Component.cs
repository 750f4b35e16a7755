namespace UnityEngine
{
    public class Component : Object
    {
        public Transform transform => throw new System.NotImplementedException();
    }
}
