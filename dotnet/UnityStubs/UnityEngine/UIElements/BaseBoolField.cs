namespace UnityEngine.UIElements
{
    public abstract class BaseBoolField : BaseField<bool>
    {
    }
}
