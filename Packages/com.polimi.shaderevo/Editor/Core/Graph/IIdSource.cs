#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>Where new object ids and GUIDs come from; inject a seeded one for reproducible output.</summary>
    public interface IIdSource
    {
        /// <summary>A new multi-JSON object id: 32 lowercase hex digits (<c>Guid.ToString("N")</c>).</summary>
        string NewObjectId();

        /// <summary>A new GUID in the dashed form used for property and legacy node GUIDs.</summary>
        string NewGuid();
    }
}
