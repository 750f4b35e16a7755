#nullable enable
using System;
using System.Globalization;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// The session's one random generator (xoshiro256**), usable wherever a <see cref="Random"/> is,
    /// whose state can be written down and restored: a session continued in another process (the
    /// next CLI command, the editor after a restart) draws exactly what one process would have.
    /// <see cref="Random"/>'s own state cannot be saved, and its algorithm differs between runtimes.
    /// </summary>
    public sealed class SessionRandom : Random
    {
        private ulong s0, s1, s2, s3;

        /// <summary>A generator seeded from <paramref name="seed"/> (through SplitMix64, as xoshiro's authors advise).</summary>
        public SessionRandom(int seed) : base(0)
        {
            ulong x = unchecked((ulong)(long)seed);
            s0 = SplitMix(ref x);
            s1 = SplitMix(ref x);
            s2 = SplitMix(ref x);
            s3 = SplitMix(ref x);
        }

        private SessionRandom(ulong a, ulong b, ulong c, ulong d) : base(0)
        {
            s0 = a;
            s1 = b;
            s2 = c;
            s3 = d;
        }

        /// <summary>The state, as 64 hexadecimal digits.</summary>
        public string State => string.Concat(s0.ToString("x16"), s1.ToString("x16"), s2.ToString("x16"), s3.ToString("x16"));

        /// <summary>A generator continuing from <paramref name="state"/> (<see cref="State"/>); null when it is malformed.</summary>
        public static SessionRandom? FromState(string state)
        {
            if (state == null || state.Length != 64) return null;
            var parts = new ulong[4];
            for (int i = 0; i < 4; i++)
                if (!ulong.TryParse(state.Substring(i * 16, 16), NumberStyles.AllowHexSpecifier, CultureInfo.InvariantCulture, out parts[i])) return null;
            if ((parts[0] | parts[1] | parts[2] | parts[3]) == 0) return null;
            return new SessionRandom(parts[0], parts[1], parts[2], parts[3]);
        }

        /// <summary>The next 64 random bits.</summary>
        public ulong NextUInt64()
        {
            unchecked
            {
                ulong result = RotateLeft(s1 * 5, 7) * 9;
                ulong t = s1 << 17;
                s2 ^= s0;
                s3 ^= s1;
                s1 ^= s2;
                s0 ^= s3;
                s2 ^= t;
                s3 = RotateLeft(s3, 45);
                return result;
            }
        }

        /// <inheritdoc />
        protected override double Sample() => (NextUInt64() >> 11) * (1.0 / (1UL << 53));

        /// <inheritdoc />
        public override double NextDouble() => Sample();

        /// <inheritdoc />
        public override int Next() => Next(int.MaxValue);

        /// <inheritdoc />
        public override int Next(int maxValue)
        {
            if (maxValue < 0) throw new ArgumentOutOfRangeException(nameof(maxValue));
            return (int)Below((ulong)maxValue);
        }

        /// <inheritdoc />
        public override int Next(int minValue, int maxValue)
        {
            if (minValue > maxValue) throw new ArgumentOutOfRangeException(nameof(minValue));
            return (int)(minValue + (long)Below((ulong)((long)maxValue - minValue)));
        }

        /// <inheritdoc />
        public override void NextBytes(byte[] buffer)
        {
            if (buffer == null) throw new ArgumentNullException(nameof(buffer));
            NextBytes(buffer.AsSpan());
        }

        /// <inheritdoc />
        public override void NextBytes(Span<byte> buffer)
        {
            for (int i = 0; i < buffer.Length; i += 8)
            {
                ulong bits = NextUInt64();
                for (int j = 0; j < 8 && i + j < buffer.Length; j++) buffer[i + j] = (byte)(bits >> (8 * j));
            }
        }

        // Lemire's multiply-shift with rejection: unbiased over [0, bound).
        private ulong Below(ulong bound)
        {
            if (bound <= 1) return 0;
            ulong threshold = unchecked(0UL - bound) % bound;
            while (true)
            {
                ulong x = NextUInt64();
                ulong high = MultiplyHigh(x, bound, out ulong low);
                if (low >= threshold) return high;
            }
        }

        private static ulong MultiplyHigh(ulong a, ulong b, out ulong low)
        {
            unchecked
            {
                ulong aLow = (uint)a, aHigh = a >> 32, bLow = (uint)b, bHigh = b >> 32;
                ulong ll = aLow * bLow, lh = aLow * bHigh, hl = aHigh * bLow, hh = aHigh * bHigh;
                ulong middle = (ll >> 32) + (uint)lh + (uint)hl;
                low = (middle << 32) | (uint)ll;
                return hh + (lh >> 32) + (hl >> 32) + (middle >> 32);
            }
        }

        private static ulong RotateLeft(ulong x, int k) => (x << k) | (x >> (64 - k));

        private static ulong SplitMix(ref ulong x)
        {
            unchecked
            {
                ulong z = x += 0x9E3779B97F4A7C15UL;
                z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9UL;
                z = (z ^ (z >> 27)) * 0x94D049BB133111EBUL;
                return z ^ (z >> 31);
            }
        }
    }
}
