namespace UnityEngine.UIElements
{
    public abstract class TextInputBaseField<TValueType> : BaseField<TValueType>
    {
        public bool isDelayed { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
    }
}
