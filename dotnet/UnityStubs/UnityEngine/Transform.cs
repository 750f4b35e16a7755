namespace UnityEngine
{
    public class Transform : Component
    {
        protected Transform() => throw new System.NotImplementedException();
        public Vector3 position { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public Quaternion rotation { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public void Rotate(float xAngle, float yAngle, float zAngle) => throw new System.NotImplementedException();
    }
}
