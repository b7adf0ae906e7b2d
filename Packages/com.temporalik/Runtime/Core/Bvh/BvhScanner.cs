using System;
using System.Buffers;
using System.Globalization;
using System.IO;
using System.Text;

namespace TemporalIK.Core.Bvh
{
    /// <summary>
    /// Reads a BVH byte stream token by token through one reusable buffer, tracking line and column for messages.
    /// Tokens are runs of bytes separated by spaces, tabs, CR or LF; the text is ASCII except joint names (UTF-8).
    /// </summary>
    internal sealed class BvhScanner : IDisposable
    {
        const int k_BufferSize = 1 << 16;

        /// <summary>A number shorter than this is parsed in place; the buffer is refilled first when fewer bytes remain.</summary>
        const int k_NumberMargin = 64;

        readonly Stream m_Stream;
        readonly string m_Source;
        byte[] m_Buffer;
        int m_Pos;
        int m_End;
        bool m_Eof;

        /// <summary>Stream offset of m_Buffer[0].</summary>
        long m_BufferBase;

        int m_Line = 1;

        /// <summary>Stream offset of the first byte of the current line.</summary>
        long m_LineStart;

        int m_TokenLine;
        int m_TokenColumn;

        public BvhScanner(Stream stream, string source)
        {
            m_Stream = stream;
            m_Source = source;
            m_Buffer = ArrayPool<byte>.Shared.Rent(k_BufferSize);
            Fill(0);
            // A UTF-8 byte order mark is not part of the text.
            if (m_End >= 3 && m_Buffer[0] == 0xEF && m_Buffer[1] == 0xBB && m_Buffer[2] == 0xBF)
            {
                m_Pos = 3;
                m_LineStart = 3;
            }
        }

        public string Source => m_Source;

        /// <summary>Line (1-based) of the last token read.</summary>
        public int TokenLine => m_TokenLine;

        /// <summary>Column (1-based, in bytes) of the last token read.</summary>
        public int TokenColumn => m_TokenColumn;

        /// <summary>Stream bytes not yet consumed, when the stream knows its length; otherwise -1.</summary>
        public long RemainingBytes
        {
            get
            {
                if (!m_Stream.CanSeek) return -1;
                try
                {
                    return m_Stream.Length - (m_BufferBase + m_Pos);
                }
                catch (NotSupportedException)
                {
                    return -1;
                }
            }
        }

        public void Dispose()
        {
            if (m_Buffer == null) return;
            ArrayPool<byte>.Shared.Return(m_Buffer);
            m_Buffer = null;
        }

        /// <summary>
        /// Keeps the bytes from <paramref name="keepFrom"/> on, moves them to the front (growing the buffer when they
        /// fill it) and reads more after them. Returns false when the stream had nothing more.
        /// </summary>
        bool Fill(int keepFrom)
        {
            if (m_Eof) return false;
            int keep = m_End - keepFrom;
            if (keepFrom > 0)
            {
                Buffer.BlockCopy(m_Buffer, keepFrom, m_Buffer, 0, keep);
                m_BufferBase += keepFrom;
                m_Pos -= keepFrom;
                m_End = keep;
            }
            if (m_End == m_Buffer.Length)
            {
                var larger = ArrayPool<byte>.Shared.Rent(m_Buffer.Length * 2);
                Buffer.BlockCopy(m_Buffer, 0, larger, 0, m_End);
                ArrayPool<byte>.Shared.Return(m_Buffer);
                m_Buffer = larger;
            }
            int before = m_End;
            while (m_End < m_Buffer.Length)
            {
                int read = m_Stream.Read(m_Buffer, m_End, m_Buffer.Length - m_End);
                if (read <= 0)
                {
                    m_Eof = true;
                    break;
                }
                m_End += read;
            }
            return m_End > before;
        }

        static bool IsSpace(byte b) => b == (byte)' ' || b == (byte)'\t' || b == (byte)'\n' || b == (byte)'\r';

        /// <summary>Skips whitespace; returns false at the end of the stream.</summary>
        bool SkipSpace()
        {
            for (;;)
            {
                if (m_Pos >= m_End && !Fill(m_Pos)) return false;
                byte b = m_Buffer[m_Pos];
                if (b > (byte)' ') return true;
                if (b == (byte)'\n')
                {
                    m_Line++;
                    m_LineStart = m_BufferBase + m_Pos + 1;
                }
                else if (b != (byte)' ' && b != (byte)'\t' && b != (byte)'\r')
                {
                    MarkToken();
                    throw Error($"control character 0x{b:X2}", "text");
                }
                m_Pos++;
            }
        }

        void MarkToken()
        {
            m_TokenLine = m_Line;
            m_TokenColumn = (int)(m_BufferBase + m_Pos - m_LineStart) + 1;
        }

        /// <summary>
        /// The next token, valid until the next call; empty at the end of the stream (the position is still marked).
        /// </summary>
        public ReadOnlySpan<byte> NextToken()
        {
            if (!SkipSpace())
            {
                MarkToken();
                return ReadOnlySpan<byte>.Empty;
            }
            MarkToken();
            int start = m_Pos;
            int i = m_Pos;
            for (;;)
            {
                if (i >= m_End)
                {
                    int offset = i - start;
                    bool more = Fill(start);
                    start = m_Pos;
                    i = start + offset;
                    if (!more) break;
                    continue;
                }
                if (m_Buffer[i] <= (byte)' ') break;
                i++;
            }
            m_Pos = i;
            return new ReadOnlySpan<byte>(m_Buffer, start, i - start);
        }

        /// <summary>
        /// The rest of the current line after the last token, trimmed (a joint name may hold spaces or colons);
        /// marks its start. The line break stays for the next token.
        /// </summary>
        public string RestOfLine()
        {
            for (;;)
            {
                if (m_Pos >= m_End && !Fill(m_Pos)) break;
                byte b = m_Buffer[m_Pos];
                if (b != (byte)' ' && b != (byte)'\t') break;
                m_Pos++;
            }
            MarkToken();
            int start = m_Pos;
            int i = m_Pos;
            for (;;)
            {
                if (i >= m_End)
                {
                    int offset = i - start;
                    bool more = Fill(start);
                    start = m_Pos;
                    i = start + offset;
                    if (!more) break;
                    continue;
                }
                if (m_Buffer[i] == (byte)'\n') break;
                i++;
            }
            int end = i;
            while (end > start && IsSpace(m_Buffer[end - 1])) end--;
            string text = Encoding.UTF8.GetString(m_Buffer, start, end - start);
            m_Pos = i;
            return text;
        }

        public static bool Is(ReadOnlySpan<byte> token, string keyword)
        {
            if (token.Length != keyword.Length) return false;
            for (int i = 0; i < token.Length; i++)
                if (token[i] != keyword[i]) return false;
            return true;
        }

        /// <summary>A token as a message shows it: quoted, shortened, or "end of file".</summary>
        public static string Describe(ReadOnlySpan<byte> token)
        {
            if (token.IsEmpty) return "end of file";
            const int limit = 40;
            var text = Encoding.UTF8.GetString(token.Length > limit ? token.Slice(0, limit) : token);
            return token.Length > limit ? $"'{text}...'" : $"'{text}'";
        }

        public BvhException Error(string found, string expected) =>
            new BvhException(m_Source, m_TokenLine, m_TokenColumn, found, expected);

        /// <summary>Reads the next token, which must be exactly <paramref name="keyword"/>.</summary>
        public void Expect(string keyword)
        {
            var token = NextToken();
            if (!Is(token, keyword)) throw Error(Describe(token), $"'{keyword}'");
        }

        public float ReadFloat(string what)
        {
            var token = NextToken();
            int used = BvhDecimal.ParseFloat(token, out float value);
            if (used == 0 || Math.Abs(used) != token.Length) throw Error(Describe(token), what);
            if (used < 0) throw Error(Describe(token), what + " within the float range");
            return value;
        }

        public double ReadDouble(string what)
        {
            var token = NextToken();
            // Validate the syntax with the float parser (same grammar), then read at double precision.
            int used = BvhDecimal.ParseFloat(token, out _);
            if (used == 0 || Math.Abs(used) != token.Length) throw Error(Describe(token), what);
            Span<char> chars = stackalloc char[Math.Min(token.Length, 256)];
            if (token.Length > chars.Length) throw Error(Describe(token), what);
            for (int i = 0; i < token.Length; i++) chars[i] = (char)token[i];
            if (!double.TryParse(chars, NumberStyles.Float, CultureInfo.InvariantCulture, out double value) || double.IsInfinity(value))
                throw Error(Describe(token), what + " within the double range");
            return value;
        }

        /// <summary>A non-negative decimal integer of at most <paramref name="max"/>.</summary>
        public long ReadCount(string what, long max)
        {
            var token = NextToken();
            if (token.IsEmpty) throw Error(Describe(token), what);
            long n = 0;
            for (int i = 0; i < token.Length; i++)
            {
                uint d = (uint)(token[i] - (byte)'0');
                if (d > 9) throw Error(Describe(token), what);
                n = n * 10 + d;
                if (n > max) throw Error(Describe(token), $"{what} of at most {max.ToString(CultureInfo.InvariantCulture)}");
            }
            return n;
        }

        /// <summary>
        /// Reads <paramref name="count"/> numbers into a growing array (never sized from the header alone: capacity
        /// is bounded by what the rest of the stream could hold), then requires the end of the stream.
        /// </summary>
        /// <param name="describeSlot">Names value k (frame and channel) for messages.</param>
        public float[] ReadValues(int count, Func<int, string> describeSlot)
        {
            long remaining = RemainingBytes;
            // Each value needs at least one digit and one separator (the last one none).
            long bound = remaining >= 0 ? (remaining + 1) / 2 : 1 << 16;
            var values = new float[(int)Math.Min(count, Math.Max(bound, 0))];
            int n = 0;

            byte[] buf = m_Buffer;
            int pos = m_Pos, end = m_End;
            while (n < count)
            {
                byte b;
                for (;;)
                {
                    if (pos >= end)
                    {
                        m_Pos = pos;
                        if (!Fill(pos))
                        {
                            MarkToken();
                            throw Error("end of file", $"a number ({describeSlot(n)})");
                        }
                        buf = m_Buffer;
                        pos = m_Pos;
                        end = m_End;
                        continue;
                    }
                    b = buf[pos];
                    if (b > (byte)' ') break;
                    if (b == (byte)'\n')
                    {
                        m_Line++;
                        m_LineStart = m_BufferBase + pos + 1;
                    }
                    else if (b != (byte)' ' && b != (byte)'\t' && b != (byte)'\r')
                    {
                        m_Pos = pos;
                        MarkToken();
                        throw Error($"control character 0x{b:X2}", $"a number ({describeSlot(n)})");
                    }
                    pos++;
                }
                if (end - pos < k_NumberMargin && !m_Eof)
                {
                    m_Pos = pos;
                    Fill(pos);
                    buf = m_Buffer;
                    pos = m_Pos;
                    end = m_End;
                }

                int used = BvhDecimal.ParseFloat(new ReadOnlySpan<byte>(buf, pos, end - pos), out float value);
                int next = pos + (used < 0 ? -used : used);
                if (used <= 0 || (next < end && buf[next] > (byte)' ') || (next == end && !m_Eof))
                {
                    // Malformed, out of range, or longer than the margin: take the whole token and decide on it.
                    m_Pos = pos;
                    value = ReadFloat($"a number ({describeSlot(n)})");
                    buf = m_Buffer;
                    pos = m_Pos;
                    end = m_End;
                }
                else pos = next;

                if (n == values.Length)
                {
                    // Grows only as data arrives; the stream bound above keeps this rare for files.
                    Array.Resize(ref values, (int)Math.Min(count, Math.Max(16L, values.Length * 2L)));
                }
                values[n++] = value;
            }
            m_Pos = pos;

            var extra = NextToken();
            if (!extra.IsEmpty)
                throw Error(Describe(extra), $"end of file after {describeSlot(-1)}");
            return values;
        }
    }
}
