namespace UnityEngine.UIElements
{
    public enum SliderDirection
    {
        Horizontal = 0,
    }
}
