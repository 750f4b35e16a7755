namespace UnityEngine.UIElements
{
    public class IntegerField : TextValueField<int>
    {
        public IntegerField(string label) => throw new System.NotImplementedException();
    }
}
