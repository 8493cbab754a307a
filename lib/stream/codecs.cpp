// The module slamfuse-compression.so (compression.hpp): compressors through Boost.Iostreams' filters,
// decompressors on zlib, liblzma and libzstd themselves. Boost 1.74's decompressing filters cannot keep the
// promise of Decoder::read: they throw at cut data from inside the read that decoded the last bytes (which
// are then lost to the caller), and the zstd filter reads a cut zstd file as a clean end (it ignores
// ZSTD_decompressStream's "frame incomplete" hint), so a cut file would not read as truncated.
#include "modules/modules.hpp"
#include "stream/compression.hpp"

#include <boost/iostreams/close.hpp>
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filter/lzma.hpp>
#include <boost/iostreams/filter/zstd.hpp>
#include <boost/iostreams/write.hpp>
#include <cerrno>
#include <cstring>
#include <lzma.h>
#include <stdexcept>
#include <system_error>
#include <unistd.h>
#include <zlib.h>
#include <zstd.h>

namespace slamfuse::stream {
namespace {

namespace io = boost::iostreams;

constexpr std::size_t kInputBlock = 256 * 1024;       // compressed bytes read at a time
constexpr std::streamsize kOutputBlock = 1024 * 1024; // compressed bytes gathered before a write

// ---------------------------------------------------------------------------------------------------------
// Decompression: the input (prefix, then the descriptor) and one loop over a format's step.

/// What one call of a library's decompression function did.
struct Step {
    std::size_t consumed = 0, produced = 0;
    bool at_end = false;         // the compressed data consumed so far ends where its format says it may end
    const char* error = nullptr; // the data is corrupt: the library's reason
};

class StreamingDecoder : public Decoder {
  public:
    /// `prefix`: the first bytes, already read from `fd` by the caller.
    StreamingDecoder(int fd, std::vector<std::byte> prefix)
        : fd_(fd), input_(std::move(prefix)), size_(input_.size()) {}

    std::size_t read(std::byte* out, std::size_t size) override {
        std::size_t produced = 0;
        while (produced == 0 && status_ == Status::Reading) {
            if (pending_error_) return fail(Status::Corrupt, pending_error_);
            if (begin_ == size_ && !eof_) refill();
            const bool drained = begin_ == size_; // and eof_: this call can only flush what the library holds
            const Step s = step(input_.data() + begin_, size_ - begin_, out, size, drained);
            begin_ += s.consumed;
            produced = s.produced;
            at_end_ = s.at_end || (at_end_ && s.consumed == 0);
            if (s.error) {
                // Whatever decoded before the fault goes out first; the fault comes with the next call.
                if (produced > 0)
                    pending_error_ = s.error;
                else
                    return fail(Status::Corrupt, s.error);
            } else if (drained && produced == 0) {
                status_ = at_end_ ? Status::End : Status::Truncated;
            }
        }
        return produced;
    }

  protected:
    /// One call of the library: decode from `in` into `out`; `finish` when no input will follow.
    virtual Step step(const std::byte* in, std::size_t in_size, std::byte* out, std::size_t out_size,
                      bool finish) = 0;

  private:
    std::size_t fail(Status status, const char* message) {
        status_ = status;
        message_ = message;
        return 0;
    }
    void refill() {
        if (input_.size() < kInputBlock) input_.resize(kInputBlock);
        begin_ = size_ = 0;
        for (;;) {
            const ssize_t n = ::read(fd_, input_.data(), input_.size());
            if (n > 0) {
                size_ = static_cast<std::size_t>(n);
                return;
            }
            if (n == 0) {
                eof_ = true;
                return;
            }
            if (errno != EINTR) throw std::system_error(errno, std::generic_category(), "read");
        }
    }

    int fd_;
    std::vector<std::byte> input_;
    std::size_t begin_ = 0, size_ = 0;
    bool eof_ = false, at_end_ = false;
    const char* pending_error_ = nullptr;
};

/// gzip (RFC 1952) through zlib; members one after another are one stream, as gzip -d reads them.
class GzipDecoder final : public StreamingDecoder {
  public:
    GzipDecoder(int fd, std::vector<std::byte> prefix) : StreamingDecoder(fd, std::move(prefix)) {
        if (inflateInit2(&z_, 16 + MAX_WBITS) != Z_OK) throw std::bad_alloc();
    }
    ~GzipDecoder() override { inflateEnd(&z_); }

  private:
    Step step(const std::byte* in, std::size_t in_size, std::byte* out, std::size_t out_size, bool) override {
        if (member_done_ && in_size > 0) { // the next member
            inflateReset(&z_);
            member_done_ = false;
        }
        z_.next_in = reinterpret_cast<Bytef*>(const_cast<std::byte*>(in));
        z_.avail_in = static_cast<uInt>(std::min<std::size_t>(in_size, UINT32_MAX));
        z_.next_out = reinterpret_cast<Bytef*>(out);
        z_.avail_out = static_cast<uInt>(std::min<std::size_t>(out_size, UINT32_MAX));
        const int result = inflate(&z_, Z_NO_FLUSH);
        Step s;
        s.consumed = static_cast<std::size_t>(reinterpret_cast<const std::byte*>(z_.next_in) - in);
        s.produced = static_cast<std::size_t>(reinterpret_cast<std::byte*>(z_.next_out) - out);
        if (result == Z_STREAM_END)
            member_done_ = true;
        else if (result != Z_OK && result != Z_BUF_ERROR)
            s.error = z_.msg ? z_.msg : "invalid gzip data";
        s.at_end = member_done_;
        return s;
    }

    z_stream z_{};
    bool member_done_ = false;
};

/// xz (the .xz file format) through liblzma; concatenated streams are one stream, as xz -d reads them.
class XzDecoder final : public StreamingDecoder {
  public:
    XzDecoder(int fd, std::vector<std::byte> prefix) : StreamingDecoder(fd, std::move(prefix)) {
        if (lzma_stream_decoder(&x_, UINT64_MAX, LZMA_CONCATENATED) != LZMA_OK) throw std::bad_alloc();
    }
    ~XzDecoder() override { lzma_end(&x_); }

  private:
    Step step(const std::byte* in, std::size_t in_size, std::byte* out, std::size_t out_size,
              bool finish) override {
        x_.next_in = reinterpret_cast<const std::uint8_t*>(in);
        x_.avail_in = in_size;
        x_.next_out = reinterpret_cast<std::uint8_t*>(out);
        x_.avail_out = out_size;
        // LZMA_CONCATENATED: the end shows only under LZMA_FINISH, once no input follows.
        const lzma_ret result = lzma_code(&x_, finish ? LZMA_FINISH : LZMA_RUN);
        Step s;
        s.consumed = static_cast<std::size_t>(reinterpret_cast<const std::byte*>(x_.next_in) - in);
        s.produced = static_cast<std::size_t>(reinterpret_cast<std::byte*>(x_.next_out) - out);
        s.at_end = result == LZMA_STREAM_END;
        switch (result) {
        case LZMA_OK:
        case LZMA_STREAM_END:
        case LZMA_BUF_ERROR: // no progress: at the end of the input, the data was cut
            break;
        case LZMA_FORMAT_ERROR:
            s.error = "not xz data";
            break;
        case LZMA_OPTIONS_ERROR:
            s.error = "unsupported xz options";
            break;
        case LZMA_DATA_ERROR:
            s.error = "compressed data is corrupt";
            break;
        case LZMA_MEM_ERROR:
            s.error = "out of memory";
            break;
        default:
            s.error = "xz decoder error";
            break;
        }
        return s;
    }

    lzma_stream x_ = LZMA_STREAM_INIT;
};

/// zstd (RFC 8878) through libzstd; frames one after another are one stream, as zstd -d reads them.
class ZstdDecoder final : public StreamingDecoder {
  public:
    ZstdDecoder(int fd, std::vector<std::byte> prefix)
        : StreamingDecoder(fd, std::move(prefix)), z_(ZSTD_createDStream()) {
        if (!z_) throw std::bad_alloc();
    }
    ~ZstdDecoder() override { ZSTD_freeDStream(z_); }

  private:
    Step step(const std::byte* in, std::size_t in_size, std::byte* out, std::size_t out_size, bool) override {
        ZSTD_inBuffer input{in, in_size, 0};
        ZSTD_outBuffer output{out, out_size, 0};
        const std::size_t hint = ZSTD_decompressStream(z_, &output, &input);
        Step s;
        s.consumed = input.pos;
        s.produced = output.pos;
        if (ZSTD_isError(hint)) s.error = ZSTD_getErrorName(hint);
        s.at_end = !s.error && hint == 0; // 0: a frame is complete and flushed
        return s;
    }

    ZSTD_DStream* z_;
};

// ---------------------------------------------------------------------------------------------------------
// Compression through Boost.Iostreams' filters, into a sink on the descriptor.

struct DescriptorSink {
    using char_type = char;
    using category = io::sink_tag;
    int fd;
    std::streamsize write(const char* bytes, std::streamsize size) {
        for (std::streamsize done = 0; done < size;) {
            const ssize_t n = ::write(fd, bytes + done, static_cast<std::size_t>(size - done));
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) throw std::system_error(errno, std::generic_category(), "write");
            done += n;
        }
        return size;
    }
};

template <class Filter> class FilterEncoder final : public Encoder {
  public:
    FilterEncoder(int fd, Filter filter) : sink_{fd}, filter_(std::move(filter)) {}

    void write(std::span<const std::byte> bytes) override {
        const char* at = reinterpret_cast<const char*>(bytes.data());
        for (std::streamsize left = static_cast<std::streamsize>(bytes.size()); left > 0;) {
            const std::streamsize n = io::write(filter_, sink_, at, left);
            if (n <= 0) throw std::runtime_error("the compressor took no input");
            at += n;
            left -= n;
        }
    }
    void finish() override {
        if (finished_) return;
        finished_ = true;
        io::close(filter_, sink_, std::ios_base::out);
    }

  private:
    DescriptorSink sink_;
    Filter filter_;
    bool finished_ = false;
};

std::unique_ptr<Decoder> make_decoder(Compression compression, int fd, std::vector<std::byte> prefix) {
    switch (compression) {
    case Compression::Gzip:
        return std::make_unique<GzipDecoder>(fd, std::move(prefix));
    case Compression::Xz:
        return std::make_unique<XzDecoder>(fd, std::move(prefix));
    case Compression::Zstd:
        return std::make_unique<ZstdDecoder>(fd, std::move(prefix));
    case Compression::None:
        break;
    }
    throw std::invalid_argument("no decoder for an uncompressed stream");
}

std::unique_ptr<Encoder> make_encoder(Compression compression, int fd) {
    switch (compression) {
    case Compression::Gzip:
        return std::make_unique<FilterEncoder<io::gzip_compressor>>(
            fd, io::gzip_compressor(io::gzip_params(), kOutputBlock));
    case Compression::Xz:
        return std::make_unique<FilterEncoder<io::lzma_compressor>>(
            fd, io::lzma_compressor(io::lzma_params(), kOutputBlock));
    case Compression::Zstd:
        return std::make_unique<FilterEncoder<io::zstd_compressor>>(
            fd, io::zstd_compressor(io::zstd_params(), kOutputBlock));
    case Compression::None:
        break;
    }
    throw std::invalid_argument("no encoder for an uncompressed stream");
}

const CompressionModule kTable{make_decoder, make_encoder};

} // namespace
} // namespace slamfuse::stream

SLAMFUSE_MODULE(slamfuse::stream::kTable)
