namespace UnityEngine.UIElements
{
    public abstract class TextInputBaseField<TValueType> : BaseField<TValueType>
    {
        internal TextInputBaseField(string label) : base(label) => throw new System.NotImplementedException();
        public bool isDelayed { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
    }
}
