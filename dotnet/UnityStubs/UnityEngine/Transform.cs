namespace UnityEngine
{
    public class Transform : Component
    {
        public Vector3 position { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public Quaternion rotation { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
    }
}
