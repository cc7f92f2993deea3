// ByteIo (private): little-endian reader with a bounds check on every read, and a matching writer.
#pragma once

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <cstring>
#include <type_traits>

namespace input::detail {

class ByteReader {
public:
    explicit ByteReader(QByteArrayView bytes) : m_p(bytes.data()), m_left(bytes.size()) {}

    template <typename T> bool read(T& out) {
        static_assert(std::is_trivially_copyable_v<T>);
        if (m_left < qsizetype(sizeof(T)))
            return false;
        std::memcpy(&out, m_p, sizeof(T)); // the wire is little-endian, so is every supported host
        m_p += sizeof(T);
        m_left -= sizeof(T);
        return true;
    }
    bool skip(qsizetype n) {
        if (n < 0 || n > m_left)
            return false;
        m_p += n;
        m_left -= n;
        return true;
    }
    /// NUL-terminated string of at most `maxLen` bytes (terminator included).
    bool cstring(QString& out, qsizetype maxLen = 256) {
        const qsizetype limit = std::min(maxLen, m_left);
        const void* nul = std::memchr(m_p, 0, size_t(limit));
        if (!nul)
            return false;
        const qsizetype n = static_cast<const char*>(nul) - m_p;
        out = QString::fromUtf8(m_p, n);
        m_p += n + 1;
        m_left -= n + 1;
        return true;
    }
    qsizetype remaining() const { return m_left; }
    const char* data() const { return m_p; }

private:
    const char* m_p;
    qsizetype m_left;
};

class ByteWriter {
public:
    template <typename T> void write(T v) {
        static_assert(std::is_trivially_copyable_v<T>);
        m_bytes.append(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    /// NUL-terminated UTF-8, cut (at a character boundary) to the `maxLen` bytes, terminator
    /// included, that ByteReader::cstring accepts: a long name must not make the packet unreadable.
    void cstring(const QString& s, qsizetype maxLen = 256) {
        QByteArray utf8 = s.toUtf8();
        // Stop at an embedded NUL: the reader would end the string there.
        if (const qsizetype nul = utf8.indexOf('\0'); nul >= 0)
            utf8.truncate(nul);
        if (utf8.size() > maxLen - 1) {
            qsizetype n = maxLen - 1;
            while (n > 0 && (quint8(utf8[n]) & 0xC0) == 0x80) // not inside a multi-byte character
                --n;
            utf8.truncate(n);
        }
        m_bytes.append(utf8);
        m_bytes.append('\0');
    }
    qsizetype size() const { return m_bytes.size(); }
    /// Writes a placeholder i32 and returns its offset, for a byte count filled in by patch().
    qsizetype placeholder() {
        write<qint32>(0);
        return m_bytes.size() - 4;
    }
    void patchByteCount(qsizetype at) {
        const qint32 n = qint32(m_bytes.size() - at - 4);
        std::memcpy(m_bytes.data() + at, &n, 4);
    }
    QByteArray& bytes() { return m_bytes; }

private:
    QByteArray m_bytes;
};

} // namespace input::detail
