#nullable enable
using System;
using System.Security.Cryptography;
using System.Text;

namespace Polimi.ShaderEvo.Core.Upgrade
{
    /// <summary>
    /// The deterministic ("name-based") object ids Shader Graph gives nodes, slots and properties
    /// when it upgrades a legacy graph, so the generated shader does not churn on every import.
    /// The algorithm is Unity's (<c>JsonObject.GenerateNamespaceUUID</c>), quirks included: the id
    /// is the first 16 bytes of SHA-1(namespace bytes ‖ UTF-8 name) with the version and variant
    /// bits set as <c>b[6] = (b[6] &amp; 0x0F) | 0x80</c> and <c>b[8] = (b[8] &amp; 0x3F) | 0x80</c>; the
    /// namespace is taken in .NET's little-endian GUID byte order (Unity's intended swap to network
    /// order is a no-op), so the result is not an RFC 4122 version-5 UUID and must not be "fixed".
    /// </summary>
    public static class NameBasedGuid
    {
        /// <summary>
        /// The namespace Unity falls back to when the namespace string is not a GUID
        /// (<c>6ba7b812-9dad-11d1-80b4-00c04fd430c8</c>, RFC 4122's X.500 namespace).
        /// </summary>
        public static readonly Guid FallbackNamespace = new Guid("6ba7b812-9dad-11d1-80b4-00c04fd430c8");

        /// <summary>The id for <paramref name="name"/> in namespace <paramref name="namespaceId"/>.</summary>
        public static Guid Create(Guid namespaceId, string name)
        {
            if (name == null) throw new ArgumentNullException(nameof(name));
            byte[] namespaceBytes = namespaceId.ToByteArray();
            byte[] nameBytes = Encoding.UTF8.GetBytes(name);
            var input = new byte[namespaceBytes.Length + nameBytes.Length];
            Buffer.BlockCopy(namespaceBytes, 0, input, 0, namespaceBytes.Length);
            Buffer.BlockCopy(nameBytes, 0, input, namespaceBytes.Length, nameBytes.Length);
            byte[] hash;
            using (var sha1 = SHA1.Create()) hash = sha1.ComputeHash(input);
            var bytes = new byte[16];
            Array.Copy(hash, bytes, 16);
            bytes[6] = (byte)((bytes[6] & 0x0F) | 0x80);
            bytes[8] = (byte)((bytes[8] & 0x3F) | 0x80);
            return new Guid(bytes);
        }

        /// <summary>
        /// The id for <paramref name="name"/> in the namespace written as <paramref name="namespaceId"/>
        /// (any form <see cref="Guid.TryParse(string, out Guid)"/> accepts, e.g. a legacy node's dashed
        /// <c>m_GuidSerialized</c> or a <c>.meta</c> file's 32-digit asset GUID); a string that is not a
        /// GUID falls back to <see cref="FallbackNamespace"/>, as in Unity.
        /// </summary>
        public static Guid Create(string? namespaceId, string name) =>
            Create(Guid.TryParse(namespaceId ?? "", out var parsed) ? parsed : FallbackNamespace, name);

        /// <summary>The id as Shader Graph writes object ids: 32 lowercase hex digits (<c>Guid.ToString("N")</c>).</summary>
        public static string CreateId(Guid namespaceId, string name) => Create(namespaceId, name).ToString("N");

        /// <summary>The id as Shader Graph writes object ids; see <see cref="Create(string, string)"/> for the namespace.</summary>
        public static string CreateId(string? namespaceId, string name) => Create(namespaceId, name).ToString("N");
    }
}
