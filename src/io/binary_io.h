// binary_io.h: the record stream of checkpoint files: named, typed little-endian records.
//
// A record is: name (u16 length + bytes), a type tag (u8), then the value: scalars as 8 bytes
// (int and bool widened to int64), Vec3 as 3 doubles, strings and vectors as a u64 count and the
// elements. The reader checks each record's name and type against what it expects, and every
// count against the bytes left, so a truncated, foreign or mismatched file is an InputError that
// names the record and the byte offset, never an over-long allocation or an out-of-bounds read.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "core/vec3.h"
#include "state/state.h"
#include "state/state_fields.h"

namespace rheo {

enum class RecordType : std::uint8_t {
    i64 = 1, f64 = 2, vec3 = 3, str = 4, vec_f64 = 5, vec_i32 = 6, vec_i64 = 7, vec_char = 8,
    bodies = 9, drives = 10, segments = 11,
};

template <class T> constexpr RecordType vector_tag();
template <> constexpr RecordType vector_tag<double>() { return RecordType::vec_f64; }
template <> constexpr RecordType vector_tag<int>() { return RecordType::vec_i32; }
template <> constexpr RecordType vector_tag<std::int64_t>() { return RecordType::vec_i64; }
template <> constexpr RecordType vector_tag<char>() { return RecordType::vec_char; }

// Where a streaming ByteWriter sends its bytes, in order, in chunks of about kChunk bytes (a
// checkpoint goes to its file this way, never as a whole copy in memory).
class ByteSink {
public:
    virtual ~ByteSink() = default;
    virtual void write(const char* p, std::size_t n) = 0;
};

class ByteWriter {
public:
    static constexpr std::size_t kChunk = 1 << 20;
    ByteWriter() = default;
    // Streams into `sink` (bytes() then holds only what flush() has not sent yet).
    explicit ByteWriter(ByteSink* sink) : sink_(sink) {}

    void raw(const void* p, std::size_t n) {
        if (sink_ && buf_.size() + n > kChunk) {
            flush();
            if (n >= kChunk) {  // a large array goes straight from the State to the sink
                sink_->write(static_cast<const char*>(p), n);
                return;
            }
        }
        buf_.append(static_cast<const char*>(p), n);
    }
    void flush() {
        if (sink_ && !buf_.empty()) sink_->write(buf_.data(), buf_.size());
        buf_.clear();
    }
    template <class T> void pod(const T& v) { raw(&v, sizeof v); }

    void operator()(const std::string& name, std::int64_t v) { head(name, RecordType::i64); pod(v); }
    void operator()(const std::string& name, int v) { (*this)(name, static_cast<std::int64_t>(v)); }
    void operator()(const std::string& name, bool v) { (*this)(name, static_cast<std::int64_t>(v)); }
    void operator()(const std::string& name, double v) { head(name, RecordType::f64); pod(v); }
    void operator()(const std::string& name, const Vec3& v) {
        head(name, RecordType::vec3);
        pod(v.x), pod(v.y), pod(v.z);
    }
    void operator()(const std::string& name, const std::string& v) {
        head(name, RecordType::str);
        pod(static_cast<std::uint64_t>(v.size()));
        raw(v.data(), v.size());
    }
    template <class T>
    void operator()(const std::string& name, const std::vector<T>& v) {
        head(name, vector_tag<T>());
        pod(static_cast<std::uint64_t>(v.size()));
        if (!v.empty()) raw(v.data(), v.size() * sizeof(T));
    }
    void operator()(const std::string& name, const std::vector<MeshBodyState>& v) {
        head(name, RecordType::bodies);
        pod(static_cast<std::uint64_t>(v.size()));
        for (const auto& b : v) for_each_body_field(b, *this);
    }
    void operator()(const std::string& name, const std::vector<Motion>& v) {
        head(name, RecordType::drives);
        pod(static_cast<std::uint64_t>(v.size()));
        for (const auto& d : v) for_each_drive_field(d, *this);
    }
    void operator()(const std::string& name, const std::vector<MotionSegment>& v) {
        head(name, RecordType::segments);
        pod(static_cast<std::uint64_t>(v.size()));
        for (const auto& g : v) for_each_segment_field(g, *this);
    }

    const std::string& bytes() const { return buf_; }

private:
    void head(const std::string& name, RecordType t) {
        pod(static_cast<std::uint16_t>(name.size()));
        raw(name.data(), name.size());
        pod(static_cast<std::uint8_t>(t));
    }
    std::string buf_;
    ByteSink* sink_ = nullptr;
};

class ByteReader {
public:
    // `where` labels error messages (the file); `base` is the offset of `data` in the file.
    ByteReader(const char* data, std::size_t size, std::string where, std::size_t base = 0)
        : p_(data), size_(size), where_(std::move(where)), base_(base) {}

    void raw(void* out, std::size_t n, const char* what) {
        if (n > size_ - pos_)
            fail(fmt::format("truncated: {} needs {} bytes, {} left", what, n, size_ - pos_));
        std::memcpy(out, p_ + pos_, n);
        pos_ += n;
    }
    template <class T> T pod(const char* what) {
        T v;
        raw(&v, sizeof v, what);
        return v;
    }

    void operator()(const std::string& name, std::int64_t& v) { head(name, RecordType::i64); v = pod<std::int64_t>(name.c_str()); }
    void operator()(const std::string& name, int& v) {
        std::int64_t w = 0;
        (*this)(name, w);
        if (w < INT32_MIN || w > INT32_MAX) fail(fmt::format("record '{}': {} is out of range", name, w));
        v = static_cast<int>(w);
    }
    void operator()(const std::string& name, bool& v) {
        std::int64_t w = 0;
        (*this)(name, w);
        v = w != 0;
    }
    void operator()(const std::string& name, double& v) { head(name, RecordType::f64); v = pod<double>(name.c_str()); }
    void operator()(const std::string& name, Vec3& v) {
        head(name, RecordType::vec3);
        v.x = pod<double>(name.c_str()), v.y = pod<double>(name.c_str()), v.z = pod<double>(name.c_str());
    }
    void operator()(const std::string& name, std::string& v) {
        head(name, RecordType::str);
        const auto n = count(name, 1);
        v.assign(p_ + pos_, n);
        pos_ += n;
    }
    template <class T>
    void operator()(const std::string& name, std::vector<T>& v) {
        head(name, vector_tag<T>());
        const auto n = count(name, sizeof(T));
        v.resize(n);
        if (n) raw(v.data(), n * sizeof(T), name.c_str());
    }
    void operator()(const std::string& name, std::vector<MeshBodyState>& v) {
        head(name, RecordType::bodies);
        const auto n = count(name, 8 * 12);  // a body is at least 12 records
        v.assign(n, MeshBodyState{});
        for (auto& b : v) for_each_body_field(b, *this);
    }
    void operator()(const std::string& name, std::vector<Motion>& v) {
        head(name, RecordType::drives);
        const auto n = count(name, 8 * 3);  // a drive is at least 3 records
        v.assign(n, Motion{});
        for (auto& d : v) for_each_drive_field(d, *this);
    }
    void operator()(const std::string& name, std::vector<MotionSegment>& v) {
        head(name, RecordType::segments);
        const auto n = count(name, 8 * 9);  // a segment is at least 9 records
        v.assign(n, MotionSegment{});
        for (auto& g : v) for_each_segment_field(g, *this);
    }

    std::size_t offset() const { return base_ + pos_; }
    bool at_end() const { return pos_ == size_; }
    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(fmt::format("{}: {} (at byte {})", where_, what, base_ + pos_));
    }

private:
    void head(const std::string& name, RecordType t) {
        const std::size_t at = pos_;
        const auto len = pod<std::uint16_t>("a record name");
        std::string got(len > size_ - pos_ ? 0 : len, '\0');
        if (len > size_ - pos_) fail(fmt::format("truncated: record '{}' expected", name));
        raw(got.data(), len, "a record name");
        const auto tag = pod<std::uint8_t>("a record type");
        if (got != name || tag != static_cast<std::uint8_t>(t)) {
            pos_ = at;
            fail(fmt::format("record '{}' (type {}) expected, found '{}' (type {}): the file was "
                             "written by a different rheodem version or is damaged",
                             name, static_cast<int>(t), got.substr(0, 40), static_cast<int>(tag)));
        }
    }
    // Element count of a string/vector record, checked against the bytes left.
    std::uint64_t count(const std::string& name, std::size_t elem) {
        const auto n = pod<std::uint64_t>(name.c_str());
        if (n > (size_ - pos_) / elem)
            fail(fmt::format("truncated: record '{}' claims {} elements, only {} bytes left", name, n,
                             size_ - pos_));
        return n;
    }

    const char* p_;
    std::size_t size_, pos_ = 0;
    std::string where_;
    std::size_t base_;
};

}  // namespace rheo
