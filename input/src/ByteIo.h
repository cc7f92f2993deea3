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
    explicit ByteReader(QByteArrayView bytes) : p_(bytes.data()), left_(bytes.size()) {}

    template <typename T> bool read(T& out) {
        static_assert(std::is_trivially_copyable_v<T>);
        if (left_ < qsizetype(sizeof(T)))
            return false;
        std::memcpy(&out, p_, sizeof(T)); // the wire is little-endian, so is every supported host
        p_ += sizeof(T);
        left_ -= sizeof(T);
        return true;
    }
    bool skip(qsizetype n) {
        if (n < 0 || n > left_)
            return false;
        p_ += n;
        left_ -= n;
        return true;
    }
    /// NUL-terminated string of at most `maxLen` bytes (terminator included).
    bool cstring(QString& out, qsizetype maxLen = 256) {
        const qsizetype limit = std::min(maxLen, left_);
        const void* nul = std::memchr(p_, 0, size_t(limit));
        if (!nul)
            return false;
        const qsizetype n = static_cast<const char*>(nul) - p_;
        out = QString::fromUtf8(p_, n);
        p_ += n + 1;
        left_ -= n + 1;
        return true;
    }
    qsizetype remaining() const { return left_; }
    const char* data() const { return p_; }

private:
    const char* p_;
    qsizetype left_;
};

class ByteWriter {
public:
    template <typename T> void write(T v) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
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
        bytes_.append(utf8);
        bytes_.append('\0');
    }
    qsizetype size() const { return bytes_.size(); }
    /// Writes a placeholder i32 and returns its offset, for a byte count filled in by patch().
    qsizetype placeholder() {
        write<qint32>(0);
        return bytes_.size() - 4;
    }
    void patchByteCount(qsizetype at) {
        const qint32 n = qint32(bytes_.size() - at - 4);
        std::memcpy(bytes_.data() + at, &n, 4);
    }
    QByteArray& bytes() { return bytes_; }

private:
    QByteArray bytes_;
};

} // namespace input::detail
