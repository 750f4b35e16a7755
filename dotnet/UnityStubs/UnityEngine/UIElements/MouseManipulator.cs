namespace UnityEngine.UIElements
{
    public abstract class MouseManipulator : Manipulator
    {
    }
}
