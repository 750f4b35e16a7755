namespace UnityEngine
{
    public sealed class Light : Behaviour
    {
        public LightType type { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public Color color { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public float intensity { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public float range { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
    }
}
