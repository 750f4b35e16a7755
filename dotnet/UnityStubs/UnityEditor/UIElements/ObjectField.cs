using UnityEngine.UIElements;

namespace UnityEditor.UIElements
{
    public class ObjectField : BaseField<UnityEngine.Object>
    {
        public ObjectField(string label) : base(label) => throw new System.NotImplementedException();
        public System.Type objectType { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public bool allowSceneObjects { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
    }
}
