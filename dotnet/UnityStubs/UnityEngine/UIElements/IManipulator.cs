namespace UnityEngine.UIElements
{
    public interface IManipulator
    {
    }
}
