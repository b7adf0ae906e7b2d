using System;
using System.Globalization;

namespace TemporalIK.Core.Bvh
{
    /// <summary>
    /// Parses decimal numbers from ASCII bytes to the correctly rounded float (the float nearest the decimal
    /// value, ties to even), as <see cref="float.Parse(string, IFormatProvider)"/> does, without allocating.
    /// </summary>
    /// <remarks>
    /// Up to 19 significant digits go into a ulong w, so the value is w * 10^e. The double d is computed from w
    /// with at most three roundings (w to double when w &gt;= 2^53, then one or two operations with exact powers
    /// of ten up to 10^22), so |d - x| &lt; 4 ulp(d). Rounding d to float gives the float nearest x unless a float
    /// midpoint (a double: 25 significant bits) lies between d and x; that can only happen when the 29 low
    /// mantissa bits of d, which the float drops, are within 4 of the midpoint pattern 1000...0. Those values,
    /// inputs with more than 19 significant digits, and results outside the normal float range go to
    /// float.Parse on the same characters. About one value in 30 million takes that path by chance.
    /// </remarks>
    internal static class BvhDecimal
    {
        /// <summary>Longest number text handed to the fallback parser on the stack.</summary>
        const int k_StackChars = 128;

        const int k_MaxDigits = 19;

        /// <summary>The 29 double mantissa bits below a float's 23, and the pattern of a float midpoint there.</summary>
        const long k_LowMask = (1L << 29) - 1;
        const long k_Midpoint = 1L << 28;
        const long k_Margin = 8;

        static readonly double[] s_Powers =
        {
            1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
            1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
        };

        /// <summary>
        /// Parses the number at the start of <paramref name="s"/>: an optional sign, digits with an optional
        /// decimal point (at least one digit), an optional exponent. Stops at the first byte that cannot continue it.
        /// </summary>
        /// <returns>The number of bytes that form the number; 0 when <paramref name="s"/> does not start with one;
        /// the negated length when it is a number that does not fit a finite float.</returns>
        public static int ParseFloat(ReadOnlySpan<byte> s, out float value)
        {
            int i = 0;
            bool negative = false;
            if (s.Length > 0)
            {
                byte c0 = s[0];
                if (c0 == (byte)'-') { negative = true; i = 1; }
                else if (c0 == (byte)'+') i = 1;
            }

            ulong w = 0;
            int digits = 0, exponent = 0;
            bool anyDigit = false, inexact = false;
            for (; i < s.Length; i++)
            {
                uint d = (uint)(s[i] - (byte)'0');
                if (d > 9) break;
                anyDigit = true;
                if (digits < k_MaxDigits)
                {
                    w = w * 10 + d;
                    if (w != 0) digits++;
                }
                else
                {
                    exponent++;
                    inexact |= d != 0;
                }
            }
            if (i < s.Length && s[i] == (byte)'.')
            {
                for (i++; i < s.Length; i++)
                {
                    uint d = (uint)(s[i] - (byte)'0');
                    if (d > 9) break;
                    anyDigit = true;
                    if (digits < k_MaxDigits)
                    {
                        w = w * 10 + d;
                        if (w != 0) digits++;
                        exponent--;
                    }
                    else inexact |= d != 0;
                }
            }
            if (!anyDigit)
            {
                value = 0;
                return 0;
            }
            if (i < s.Length && (s[i] | 0x20) == (byte)'e')
            {
                int j = i + 1;
                bool negativeExponent = false;
                if (j < s.Length && (s[j] == (byte)'-' || s[j] == (byte)'+'))
                {
                    negativeExponent = s[j] == (byte)'-';
                    j++;
                }
                int e = 0, start = j;
                for (; j < s.Length; j++)
                {
                    uint d = (uint)(s[j] - (byte)'0');
                    if (d > 9) break;
                    if (e < 100000) e = e * 10 + (int)d;
                }
                // "1e" or "1e+" is not a number with an exponent; leave the 'e' unconsumed so the caller rejects it.
                if (j > start)
                {
                    exponent += negativeExponent ? -e : e;
                    i = j;
                }
            }

            if (w == 0)
            {
                value = negative ? -0f : 0f;
                return i;
            }
            if (!inexact && exponent >= -44 && exponent <= 44)
            {
                double x = w;
                if (exponent >= 0)
                {
                    if (exponent <= 22) x *= s_Powers[exponent];
                    else x = x * s_Powers[22] * s_Powers[exponent - 22];
                }
                else if (exponent >= -22) x /= s_Powers[-exponent];
                else x = x / s_Powers[22] / s_Powers[-exponent - 22];

                long bits = BitConverter.DoubleToInt64Bits(x);
                int biased = (int)(bits >> 52) & 0x7FF;
                long low = bits & k_LowMask;
                // Normal float range only (2^-126 <= x < 2^127); away from a float midpoint by more than the error.
                if (biased >= 1023 - 126 && biased < 1023 + 127 && (low - k_Midpoint > k_Margin || k_Midpoint - low > k_Margin))
                {
                    float f = (float)x;
                    value = negative ? -f : f;
                    return i;
                }
            }
            return Fallback(s.Slice(0, i), out value);
        }

        /// <summary>float.Parse on the characters, for the few values the fast path cannot round with certainty.</summary>
        static int Fallback(ReadOnlySpan<byte> text, out float value)
        {
            char[] rented = null;
            Span<char> chars = text.Length <= k_StackChars ? stackalloc char[k_StackChars] : (rented = new char[text.Length]);
            for (int k = 0; k < text.Length; k++) chars[k] = (char)text[k];
            bool parsed = float.TryParse(chars.Slice(0, text.Length), NumberStyles.Float, CultureInfo.InvariantCulture, out value);
            if (!parsed || float.IsInfinity(value) || float.IsNaN(value))
            {
                value = 0;
                return -text.Length;
            }
            return text.Length;
        }
    }
}
