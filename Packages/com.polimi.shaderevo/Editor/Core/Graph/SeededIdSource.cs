#nullable enable
using System;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// Version-4-shaped GUIDs drawn from a seeded <see cref="Random"/>: the same seed gives the same
    /// ids, so edits are reproducible byte for byte.
    /// </summary>
    public sealed class SeededIdSource : IIdSource
    {
        private readonly Random random;

        /// <summary>Ids drawn from <paramref name="random"/> (share it to keep one seeded stream).</summary>
        public SeededIdSource(Random random) => this.random = random ?? throw new ArgumentNullException(nameof(random));

        /// <summary>Ids drawn from a new generator seeded with <paramref name="seed"/>.</summary>
        public SeededIdSource(int seed) : this(new Random(seed)) { }

        /// <inheritdoc />
        public string NewObjectId() => Next().ToString("N");

        /// <inheritdoc />
        public string NewGuid() => Next().ToString("D");

        private Guid Next()
        {
            var bytes = new byte[16];
            random.NextBytes(bytes);
            bytes[7] = (byte)((bytes[7] & 0x0F) | 0x40); // version 4, as Guid.NewGuid gives
            bytes[8] = (byte)((bytes[8] & 0x3F) | 0x80); // RFC 4122 variant
            return new Guid(bytes);
        }
    }
}
