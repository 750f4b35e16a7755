#nullable enable
using System;
using System.Numerics;
using System.Text;

namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>
    /// Prints numbers exactly as Unity's JSON serializer (EditorJsonUtility) does, so that values
    /// written by this library survive a Unity re-save byte for byte.
    /// </summary>
    /// <remarks>
    /// Unity widens every <see cref="float"/> to <see cref="double"/> and prints it with Grisu2
    /// (Loitsch 2010) in the RapidJSON <c>dtoa</c> style, which yields 15–17 significant digits
    /// (0.1f → <c>0.10000000149011612</c>) rather than the float's shortest form. One quirk differs
    /// from upstream RapidJSON: in the fractional digit loop the scale factor for the distance to the
    /// upper boundary is 10^k for k ≤ 9 (upstream: k &lt; 9) and 0 beyond, so Unity prints
    /// <c>1066.9998779296875</c> where RapidJSON prints <c>1066.9998779296876</c>.
    /// See shadergraph-format.md §5.1.
    /// </remarks>
    public static class UnityNumberFormatter
    {
        // Longest output: '-' + 17 digits + '.' + 'e-324'-style exponent, or '0.' + 5 zeros + 17 digits,
        // or 21 integral digits + '.0'; all fit comfortably.
        private const int MaxTextLength = 32;
        private const int MaxDigits = 20;

        private const int SignificandBits = 52;
        private const ulong HiddenBit = 1UL << SignificandBits;
        private const ulong SignificandMask = HiddenBit - 1;
        private const int ExponentBias = 1023 + SignificandBits;
        private const int DenormalExponent = 1 - ExponentBias;

        // Cached powers 10^-348, 10^-340, …, 10^340: the grid every Grisu2 port (and so Unity) uses.
        // Which power is picked changes the rounding error and hence, rarely, the digits.
        private const int FirstCachedDecimalExponent = -348;
        private const int CachedDecimalExponentStep = 8;
        private const int CachedPowerCount = 87;

        // Target window for the product's binary exponent (Grisu's alpha/gamma as RapidJSON sets them).
        private const int ProductExponentTarget = -61;
        private const double Log10Of2 = 0.30102999566398114;

        private static readonly uint[] PowersOf10 =
        {
            1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000,
        };

        private static readonly ulong[] CachedSignificands = new ulong[CachedPowerCount];
        private static readonly int[] CachedBinaryExponents = new int[CachedPowerCount];

        static UnityNumberFormatter()
        {
            // Derived exactly rather than pasted as a table, so correctness follows from arithmetic.
            for (int i = 0; i < CachedPowerCount; i++)
            {
                ComputeNormalizedPowerOf10(
                    FirstCachedDecimalExponent + i * CachedDecimalExponentStep,
                    out CachedSignificands[i],
                    out CachedBinaryExponents[i]);
            }
        }

        /// <summary>Formats a <see cref="float"/> as Unity writes it: widened to double, Grisu2 with Unity's quirk.</summary>
        /// <param name="value">A finite value.</param>
        /// <returns>The JSON number text, e.g. <c>1.0</c>, <c>317.0</c>, <c>0.10000000149011612</c>.</returns>
        /// <exception cref="ArgumentOutOfRangeException"><paramref name="value"/> is NaN or infinite.</exception>
        public static string FormatFloat(float value)
        {
            return FormatDouble(value);
        }

        /// <summary>Appends a <see cref="float"/> as Unity writes it, without intermediate string allocations.</summary>
        /// <param name="builder">The destination.</param>
        /// <param name="value">A finite value.</param>
        /// <exception cref="ArgumentNullException"><paramref name="builder"/> is null.</exception>
        /// <exception cref="ArgumentOutOfRangeException"><paramref name="value"/> is NaN or infinite.</exception>
        public static void AppendFloat(StringBuilder builder, float value)
        {
            if (builder == null)
            {
                throw new ArgumentNullException(nameof(builder));
            }

            Span<char> text = stackalloc char[MaxTextLength];
            int length = Write(value, text);
            builder.Append((ReadOnlySpan<char>)text.Slice(0, length));
        }

        /// <summary>
        /// Formats a <see cref="double"/> with Unity's printer (Grisu2, RapidJSON layout, Unity's quirk).
        /// <see cref="FormatFloat"/> is this applied to the widened float.
        /// </summary>
        /// <param name="value">A finite value.</param>
        /// <returns>The JSON number text.</returns>
        /// <exception cref="ArgumentOutOfRangeException"><paramref name="value"/> is NaN or infinite.</exception>
        public static string FormatDouble(double value)
        {
            Span<char> text = stackalloc char[MaxTextLength];
            int length = Write(value, text);
            return new string(text.Slice(0, length));
        }

        private static int Write(double value, Span<char> text)
        {
            if (double.IsNaN(value) || double.IsInfinity(value))
            {
                throw new ArgumentOutOfRangeException(
                    nameof(value),
                    value,
                    "Unity's JSON number format has no representation for NaN or Infinity.");
            }

            ulong bits = unchecked((ulong)BitConverter.DoubleToInt64Bits(value));
            int position = 0;
            if ((bits >> 63) != 0)
            {
                text[position++] = '-';
                bits &= ~(1UL << 63);
            }

            if (bits == 0)
            {
                // Both zeros keep the '.0' that marks them as floats.
                text[position++] = '0';
                text[position++] = '.';
                text[position++] = '0';
                return position;
            }

            Span<char> digits = stackalloc char[MaxDigits];
            int digitCount = Grisu2(bits, digits, out int decimalExponent);
            return position + Prettify(digits.Slice(0, digitCount), decimalExponent, text.Slice(position));
        }

        /// <summary>Generates the digits of a positive finite double; value ≈ digits × 10^decimalExponent.</summary>
        private static int Grisu2(ulong bits, Span<char> digits, out int decimalExponent)
        {
            int biasedExponent = (int)(bits >> SignificandBits);
            ulong significand = bits & SignificandMask;
            DiyFp v = biasedExponent != 0
                ? new DiyFp(significand | HiddenBit, biasedExponent - ExponentBias)
                : new DiyFp(significand, DenormalExponent);

            // Upper boundary m+ = (v + next) / 2, normalized so that bit 63 is set.
            DiyFp plus = new DiyFp((v.F << 1) + 1, v.E - 1);
            while ((plus.F & (HiddenBit << 1)) == 0)
            {
                plus = new DiyFp(plus.F << 1, plus.E - 1);
            }

            plus = new DiyFp(plus.F << 10, plus.E - 10);

            // Lower boundary m- = (prev + v) / 2; it is closer when v is a power of two, as RapidJSON
            // assumes whenever the stored significand is zero.
            DiyFp minus = v.F == HiddenBit
                ? new DiyFp((v.F << 2) - 1, v.E - 2)
                : new DiyFp((v.F << 1) - 1, v.E - 1);
            minus = new DiyFp(minus.F << (minus.E - plus.E), plus.E);

            DiyFp cached = GetCachedPower(plus.E, out decimalExponent);
            DiyFp w = v.Normalize().Multiply(cached);
            DiyFp upper = plus.Multiply(cached);
            DiyFp lower = minus.Multiply(cached);

            // Shrink the interval by one unit each side so that the multiply's error cannot make the
            // digits leave the true rounding interval.
            upper = new DiyFp(upper.F - 1, upper.E);
            lower = new DiyFp(lower.F + 1, lower.E);

            return GenerateDigits(w, upper, upper.F - lower.F, digits, ref decimalExponent);
        }

        /// <summary>Picks the cached power 10^-k that puts the scaled exponent near the target window.</summary>
        private static DiyFp GetCachedPower(int binaryExponent, out int decimalExponent)
        {
            // Smallest grid exponent k with 10^k·2^binaryExponent scaled into the window.
            double minimum = Math.Ceiling((ProductExponentTarget - binaryExponent) * Log10Of2);
            int index = ((int)minimum - FirstCachedDecimalExponent + CachedDecimalExponentStep - 1) / CachedDecimalExponentStep;
            decimalExponent = -(FirstCachedDecimalExponent + index * CachedDecimalExponentStep);
            return new DiyFp(CachedSignificands[index], CachedBinaryExponents[index]);
        }

        private static int GenerateDigits(DiyFp w, DiyFp upper, ulong delta, Span<char> digits, ref int decimalExponent)
        {
            unchecked
            {
                int shift = -upper.E;
                ulong one = 1UL << shift;
                ulong fractionMask = one - 1;
                ulong distanceToUpper = upper.F - w.F;
                uint integral = (uint)(upper.F >> shift);
                ulong fractional = upper.F & fractionMask;
                int kappa = CountDecimalDigits(integral);
                int length = 0;

                while (kappa > 0)
                {
                    uint divisor = PowersOf10[kappa - 1];
                    uint digit = integral / divisor;
                    integral %= divisor;
                    if (digit != 0 || length != 0)
                    {
                        digits[length++] = (char)('0' + digit);
                    }

                    kappa--;
                    ulong rest = ((ulong)integral << shift) + fractional;
                    if (rest <= delta)
                    {
                        decimalExponent += kappa;
                        RoundWeed(digits, length, delta, rest, (ulong)PowersOf10[kappa] << shift, distanceToUpper);
                        return length;
                    }
                }

                while (true)
                {
                    fractional *= 10;
                    delta *= 10;
                    uint digit = (uint)(fractional >> shift);
                    if (digit != 0 || length != 0)
                    {
                        digits[length++] = (char)('0' + digit);
                    }

                    fractional &= fractionMask;
                    kappa--;
                    if (fractional < delta)
                    {
                        decimalExponent += kappa;
                        int scale = -kappa;

                        // Unity's quirk: the scale is applied up to 10^9 inclusive (upstream stops at 10^8).
                        ulong scaledDistance = distanceToUpper * (scale <= 9 ? PowersOf10[scale] : 0UL);
                        RoundWeed(digits, length, delta, fractional, one, scaledDistance);
                        return length;
                    }
                }
            }
        }

        /// <summary>Moves the last digit down while that brings the result closer to the exact value w.</summary>
        private static void RoundWeed(Span<char> digits, int length, ulong delta, ulong rest, ulong tenKappa, ulong distanceToUpper)
        {
            unchecked
            {
                while (rest < distanceToUpper
                       && delta - rest >= tenKappa
                       && (rest + tenKappa < distanceToUpper
                           || distanceToUpper - rest > rest + tenKappa - distanceToUpper))
                {
                    digits[length - 1]--;
                    rest += tenKappa;
                }
            }
        }

        private static int CountDecimalDigits(uint n)
        {
            int count = 1;
            while (count < PowersOf10.Length && n >= PowersOf10[count])
            {
                count++;
            }

            return count;
        }

        /// <summary>Lays out digits × 10^exponent the way RapidJSON's Prettify does (always a float lexeme).</summary>
        private static int Prettify(ReadOnlySpan<char> digits, int exponent, Span<char> text)
        {
            int length = digits.Length;
            int kk = length + exponent; // 10^(kk-1) <= value < 10^kk
            int position = 0;

            if (exponent >= 0 && kk <= 21)
            {
                // 1234e7 -> 12340000000.0
                digits.CopyTo(text);
                position = length;
                while (position < kk)
                {
                    text[position++] = '0';
                }

                text[position++] = '.';
                text[position++] = '0';
            }
            else if (kk > 0 && kk <= 21)
            {
                // 1234e-2 -> 12.34
                digits.Slice(0, kk).CopyTo(text);
                text[kk] = '.';
                digits.Slice(kk).CopyTo(text.Slice(kk + 1));
                position = length + 1;
            }
            else if (kk > -6 && kk <= 0)
            {
                // 1234e-6 -> 0.001234
                text[position++] = '0';
                text[position++] = '.';
                for (int i = kk; i < 0; i++)
                {
                    text[position++] = '0';
                }

                digits.CopyTo(text.Slice(position));
                position += length;
            }
            else
            {
                // 1e30, 1234e30 -> 1.234e33
                text[position++] = digits[0];
                if (length > 1)
                {
                    text[position++] = '.';
                    digits.Slice(1).CopyTo(text.Slice(position));
                    position += length - 1;
                }

                text[position++] = 'e';
                position += WriteExponent(kk - 1, text.Slice(position));
            }

            return position;
        }

        /// <summary>Writes a decimal exponent with no '+' and no zero padding.</summary>
        private static int WriteExponent(int exponent, Span<char> text)
        {
            int position = 0;
            if (exponent < 0)
            {
                text[position++] = '-';
                exponent = -exponent;
            }

            if (exponent >= 100)
            {
                text[position++] = (char)('0' + exponent / 100);
                exponent %= 100;
                text[position++] = (char)('0' + exponent / 10);
            }
            else if (exponent >= 10)
            {
                text[position++] = (char)('0' + exponent / 10);
            }

            text[position++] = (char)('0' + exponent % 10);
            return position;
        }

        /// <summary>Computes f and e with f·2^e = 10^decimalExponent rounded to nearest and 2^63 ≤ f &lt; 2^64.</summary>
        private static void ComputeNormalizedPowerOf10(int decimalExponent, out ulong significand, out int binaryExponent)
        {
            BigInteger numerator;
            BigInteger denominator;
            if (decimalExponent >= 0)
            {
                BigInteger power = BigInteger.Pow(10, decimalExponent);
                binaryExponent = BitLength(power) - 64;
                numerator = binaryExponent <= 0 ? power << -binaryExponent : power;
                denominator = binaryExponent <= 0 ? BigInteger.One : BigInteger.One << binaryExponent;
            }
            else
            {
                BigInteger power = BigInteger.Pow(10, -decimalExponent);
                int shift = 63 + BitLength(power); // 2^shift / 10^-d lies in (2^63, 2^64)
                binaryExponent = -shift;
                numerator = BigInteger.One << shift;
                denominator = power;
            }

            // Round half up; 10^k is never an exact tie at these magnitudes.
            BigInteger rounded = ((numerator << 1) + denominator) / (denominator << 1);
            if (BitLength(rounded) > 64)
            {
                rounded = (rounded + 1) >> 1;
                binaryExponent++;
            }

            significand = (ulong)rounded;
        }

        private static int BitLength(BigInteger value)
        {
            byte[] bytes = value.ToByteArray(); // little-endian two's complement; value is positive
            int last = bytes.Length - 1;
            while (last > 0 && bytes[last] == 0)
            {
                last--;
            }

            int bits = last * 8;
            for (int top = bytes[last]; top != 0; top >>= 1)
            {
                bits++;
            }

            return bits;
        }

        /// <summary>"Do-it-yourself floating point": value = F × 2^E with a 64-bit significand.</summary>
        private readonly struct DiyFp
        {
            public readonly ulong F;
            public readonly int E;

            public DiyFp(ulong f, int e)
            {
                F = f;
                E = e;
            }

            public DiyFp Normalize()
            {
                ulong f = F;
                int e = E;
                while ((f & (1UL << 63)) == 0)
                {
                    f <<= 1;
                    e--;
                }

                return new DiyFp(f, e);
            }

            /// <summary>High 64 bits of the 128-bit product, rounded at bit 63 of the low half.</summary>
            public DiyFp Multiply(DiyFp other)
            {
                unchecked
                {
                    const ulong Low32 = 0xFFFFFFFFUL;
                    ulong a = F >> 32;
                    ulong b = F & Low32;
                    ulong c = other.F >> 32;
                    ulong d = other.F & Low32;
                    ulong ac = a * c;
                    ulong bc = b * c;
                    ulong ad = a * d;
                    ulong bd = b * d;
                    ulong middle = (bd >> 32) + (ad & Low32) + (bc & Low32) + (1UL << 31);
                    return new DiyFp(ac + (ad >> 32) + (bc >> 32) + (middle >> 32), E + other.E + 64);
                }
            }
        }
    }
}
