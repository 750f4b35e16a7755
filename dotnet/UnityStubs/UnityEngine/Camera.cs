namespace UnityEngine
{
    public sealed class Camera : Behaviour
    {
        public float fieldOfView { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public float nearClipPlane { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public float farClipPlane { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public CameraClearFlags clearFlags { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public Color backgroundColor { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
    }
}
