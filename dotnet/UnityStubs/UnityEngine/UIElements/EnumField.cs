namespace UnityEngine.UIElements
{
    public class EnumField : BaseField<System.Enum>
    {
        public EnumField(string label, System.Enum defaultValue) => throw new System.NotImplementedException();
    }
}
