namespace UnityEngine
{
    public sealed class GameObject : Object
    {
        public T GetComponent<T>() => throw new System.NotImplementedException();
    }
}
