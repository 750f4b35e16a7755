namespace UnityEngine.UIElements
{
    public abstract class Manipulator : IManipulator
    {
    }
}
