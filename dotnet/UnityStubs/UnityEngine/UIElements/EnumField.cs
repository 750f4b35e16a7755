namespace UnityEngine.UIElements
{
    public class EnumField : BaseField<System.Enum>
    {
        public EnumField(string label, System.Enum defaultValue = null) : base(label) => throw new System.NotImplementedException();
    }
}
