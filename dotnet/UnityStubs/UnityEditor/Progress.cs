namespace UnityEditor
{
    public static class Progress
    {
        public static int Remove(int id) => throw new System.NotImplementedException();

        public enum Status
        {
            Succeeded = 1,
            Canceled = 3,
        }

        [System.Flags]
        public enum Options
        {
            None = 0,
        }

        public static int Start(string name, string description = null, Options options = Options.None, int parentId = -1) => throw new System.NotImplementedException();
        public static void Report(int id, int currentStep, int totalSteps, string description) => throw new System.NotImplementedException();
        public static void Finish(int id, Status status = Status.Succeeded) => throw new System.NotImplementedException();
        public static void RegisterCancelCallback(int id, System.Func<bool> callback) => throw new System.NotImplementedException();
    }
}
