// image.cc: the OpenImageIO side of tools/image.h (C-callable).
#include "image.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cerrno>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include <unistd.h>

using namespace OIIO;

namespace {

void set_err(char *err, size_t n, const std::string &msg)
{
    if (err && n)
        std::snprintf(err, n, "%s", msg.c_str());
}

// The same without allocating (for the handlers of allocation failures).
void set_err2(char *err, size_t n, const char *path, const char *msg)
{
    if (err && n)
        std::snprintf(err, n, "%s: %s", path ? path : "image", msg);
}

// The one message of every allocation failure, C or C++ (the CLI's other
// paths say the same).
const char *const oom = "out of memory";

// The largest image read: the CLI renders frames of at most
// TA_MAX_IMAGE_SIZE x TA_MAX_IMAGE_SIZE pixels (tools/cli_util.c,
// cli_size); a header claiming more is refused before anything is
// allocated for it. (Contact sheets of many frames are wider or taller than
// a frame, so the bound is on the pixel count; one side alone is bounded by
// the same number.)
const uint64_t max_read_pixels = (uint64_t)16384 * 16384;

// Every extern "C" entry point runs its body through this: no C++ exception
// may cross into C (it would abort the tool). std::bad_alloc (and
// std::length_error, a size the allocator refuses outright) become the
// out-of-memory message; anything else becomes a message naming the file.
template <class F> int guarded(const char *path, char *err, size_t errsize, F body)
{
    try {
        return body();
    } catch (const std::bad_alloc &) {
        set_err2(err, errsize, path, oom);
    } catch (const std::length_error &) {
        set_err2(err, errsize, path, oom);
    } catch (const std::exception &e) {
        set_err2(err, errsize, path, e.what());
    } catch (...) {
        set_err2(err, errsize, path, "unexpected failure");
    }
    return -1;
}

// Pixel counts times a per-pixel size without wrapping around.
bool size_ok(size_t w, size_t h, size_t per, size_t *out)
{
    if (w && h > SIZE_MAX / w)
        return false;
    if (per && w * h > SIZE_MAX / per)
        return false;
    *out = w * h * per;
    return true;
}

// OpenImageIO's GIF writer (its copy of gif.h) calls malloc without checking
// the result: per frame w*h*4 bytes for the palette search and 2 MiB for the
// LZW code tree, once w*h*4 for the previous frame, and writes through a
// NULL pointer when they fail (a segmentation fault, not an error). So the
// writer keeps that much memory itself and lends it to each OpenImageIO
// call: freed just before the call (the writer is single-threaded there, so
// its allocations find the room), taken back just after; when it cannot be
// taken back, memory is short and the writer stops with the out-of-memory
// message before the next call could crash.
class reserve {
public:
    explicit reserve(size_t n) : n_(n), p_(std::malloc(n)) {}
    ~reserve() { std::free(p_); }
    reserve(const reserve &) = delete;
    reserve &operator=(const reserve &) = delete;
    bool held() const { return p_ != nullptr; }
    void lend()
    {
        std::free(p_);
        p_ = nullptr;
    }
    // Takes the memory back; touching it makes it real (an over-committing
    // kernel would otherwise hand out address space it cannot back).
    bool take_back()
    {
        p_ = std::malloc(n_);
        if (p_)
            std::memset(p_, 0, n_);
        return p_ != nullptr;
    }

private:
    size_t n_;
    void *p_;
};

std::string temp_name(const char *path)
{
    // Same directory, so the rename is atomic; the real extension last so
    // format plugins that look at the name still see it.
    std::string p(path);
    std::string::size_type slash = p.rfind('/');
    std::string dir = slash == std::string::npos ? "" : p.substr(0, slash + 1);
    std::string base = slash == std::string::npos ? p : p.substr(slash + 1);
    std::string::size_type dot = base.rfind('.');
    std::string ext = dot == std::string::npos ? "" : base.substr(dot);
    return dir + "." + base + ".tmp" + std::to_string((long)getpid()) + ext;
}

std::vector<float> encode(const float *rgb, size_t n, bool srgb)
{
    std::vector<float> v(rgb, rgb + n);
    for (float &x : v) {
        if (!(x == x))
            x = 0;
        if (srgb)
            x = tai_srgb_encode(x < 0 ? 0 : (x > 1 ? 1 : x));
    }
    return v;
}

// The encoded file is built in memory (OpenImageIO's writers ignore failed
// writes: a full disk gave a truncated file and success), then written here
// with every step checked.
int finish(std::unique_ptr<ImageOutput> &out, Filesystem::IOVecOutput &mem,
           const std::string &tmp, const char *path, char *err, size_t errsize)
{
    if (!out->close()) {
        set_err(err, errsize, std::string(path) + ": " + out->geterror());
        return -1;
    }
    const std::vector<unsigned char> &b = mem.buffer();
    FILE *f = std::fopen(tmp.c_str(), "wb");
    if (!f) {
        set_err(err, errsize, std::string(path) + ": " + std::strerror(errno));
        return -1;
    }
    errno = 0;
    bool ok = std::fwrite(b.data(), 1, b.size(), f) == b.size();
    ok = std::fflush(f) == 0 && ok;
    int e = errno;
    if (std::fclose(f) != 0 && ok) {
        ok = false;
        e = errno;
    }
    if (!ok) {
        set_err(err, errsize, std::string(path) + ": " + std::strerror(e ? e : EIO));
        std::remove(tmp.c_str());
        return -1;
    }
    if (std::rename(tmp.c_str(), path) != 0) {
        set_err(err, errsize, std::string(path) + ": " + std::strerror(errno));
        std::remove(tmp.c_str());
        return -1;
    }
    return 0;
}

} // namespace

extern "C" float tai_srgb_encode(float v)
{
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

extern "C" float tai_srgb_decode(float v)
{
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

namespace {

int write_body(const char *path, int w, int h, const float *rgb, int depth, int srgb, char *err,
               size_t errsize)
{
    size_t n;
    if (!size_ok((size_t)w, (size_t)h, 3 * sizeof(float), &n)) {
        set_err2(err, errsize, path, oom);
        return -1;
    }
    auto out = ImageOutput::create(path);
    if (!out) {
        set_err(err, errsize, std::string(path) + ": no image format for this file name");
        return -1;
    }
    TypeDesc t = depth == 8 ? TypeDesc::UINT8
               : depth == 16 ? (std::strcmp(out->format_name(), "openexr") ? TypeDesc::UINT16
                                                                           : TypeDesc::HALF)
               : TypeDesc::FLOAT;
    bool isfloat = t == TypeDesc::FLOAT || t == TypeDesc::HALF;
    ImageSpec spec(w, h, 3, t);
    spec.attribute("oiio:ColorSpace", srgb && !isfloat ? "sRGB" : "linear");
    /* The TIFF and OpenEXR writers stamp the current time when the spec
     * has none: a fixed stamp keeps the same input the same bytes (PNG
     * has no stamp unless given one, and keeps none). */
    if (std::strcmp(out->format_name(), "png"))
        spec.attribute("DateTime", "1970:01:01 00:00:00");
    if (!srgb && !std::strcmp(out->format_name(), "png"))
        spec.attribute("oiio:Gamma", 1.0f);
    std::string tmp = temp_name(path);
    std::vector<float> px = encode(rgb, (size_t)w * h * 3, srgb && !isfloat);
    Filesystem::IOVecOutput mem;
    if (!out->set_ioproxy(&mem) || !out->open(tmp, spec)) {
        set_err(err, errsize, std::string(path) + ": " + out->geterror());
        return -1;
    }
    if (!out->write_image(TypeDesc::FLOAT, px.data())) {
        set_err(err, errsize, std::string(path) + ": " + out->geterror());
        out->close();
        return -1;
    }
    return finish(out, mem, tmp, path, err, errsize);
}

int write_gif_body(const char *path, int w, int h, int n, const float *const *frames, double fps,
                   char *err, size_t errsize)
{
    size_t px4;
    if (!size_ok((size_t)w, (size_t)h, 4, &px4) || px4 > (SIZE_MAX - (8u << 20)) / 2) {
        set_err2(err, errsize, path, oom);
        return -1;
    }
    auto out = ImageOutput::create(path);
    if (!out || std::strcmp(out->format_name(), "gif")) {
        set_err(err, errsize, std::string(path) + ": not a .gif file name");
        return -1;
    }
    ImageSpec spec(w, h, 3, TypeDesc::UINT8);
    int rate[2] = { (int)std::lround(fps * 100), 100 };
    spec.attribute("FramesPerSecond", TypeRational, rate);
    spec.attribute("oiio:ColorSpace", "sRGB");
    std::vector<ImageSpec> specs((size_t)n, spec);
    std::string tmp = temp_name(path);
    // The encoded file grows in memory; its room is taken up front (at most
    // 12-bit codes, 1.5 bytes a pixel, plus sub-block and frame headers,
    // an eighth of the frames' own floats), so that growing it cannot take
    // the memory lent below.
    std::vector<unsigned char> file;
    double bound = ((double)px4 / 4 * (1.5 + 1.0 / 128) + 4096) * n;
    if (!(bound < (double)(SIZE_MAX / 2)))
        return set_err2(err, errsize, path, oom), -1;
    file.reserve((size_t)bound);
    Filesystem::IOVecOutput mem(file);
    reserve room(2 * px4 + (8u << 20));
    // When the memory cannot be taken back, the writer is abandoned, not
    // closed: closing encodes the pending frame, with the unchecked
    // allocations memory is now too short for. (Its memory goes back when
    // the tool exits; nothing was written to disk yet.)
    auto short_of_memory = [&] {
        out.release();
        set_err2(err, errsize, path, oom);
        return -1;
    };
    if (!room.held())
        return short_of_memory();
    room.lend();
    bool ok = out->set_ioproxy(&mem) && out->open(tmp, n, specs.data());
    if (!room.take_back())
        return short_of_memory();
    if (!ok) {
        set_err(err, errsize, std::string(path) + ": " + out->geterror());
        room.lend();
        out->close();
        return -1;
    }
    for (int i = 0; i < n; i++) {
        std::vector<float> px = encode(frames[i], (size_t)w * h * 3, true);
        room.lend();
        ok = (!i || out->open(tmp, specs[(size_t)i], ImageOutput::AppendSubimage)) &&
             out->write_image(TypeDesc::FLOAT, px.data());
        if (!room.take_back())
            return short_of_memory();
        if (!ok) {
            set_err(err, errsize, std::string(path) + ": frame " + std::to_string(i) + ": " +
                                      out->geterror());
            room.lend();
            out->close();
            return -1;
        }
    }
    // close() encodes the last frame: the same loan. (finish() closes
    // again, which does nothing on a closed writer.)
    room.lend();
    ok = out->close();
    if (!room.take_back())
        return short_of_memory();
    if (!ok) {
        set_err(err, errsize, std::string(path) + ": " + out->geterror());
        return -1;
    }
    return finish(out, mem, tmp, path, err, errsize);
}

int read_body(const char *path, int sub, int *w, int *h, float **rgb, int *nsub, char *err,
              size_t errsize)
{
    auto in = ImageInput::open(path);
    if (!in) {
        set_err(err, errsize, std::string(path) + ": " + geterror());
        return -1;
    }
    if (nsub) {
        int k = 0;
        while (in->seek_subimage(k, 0))
            k++;
        *nsub = k;
    }
    if (!in->seek_subimage(sub, 0)) {
        set_err(err, errsize, std::string(path) + ": no subimage " + std::to_string(sub));
        return -1;
    }
    const ImageSpec &spec = in->spec();
    int nc = spec.nchannels;
    // The header's claims checked before anything is allocated for them.
    if (spec.width < 1 || spec.height < 1 || nc < 1 || spec.depth != 1 ||
        (uint64_t)spec.width * (uint64_t)spec.height > max_read_pixels) {
        set_err(err, errsize,
                std::string(path) + ": the image claims " + std::to_string(spec.width) + "x" +
                    std::to_string(spec.height) + " pixels" +
                    (spec.depth != 1 ? " x " + std::to_string(spec.depth) + " slices" : "") +
                    " in " + std::to_string(nc) +
                    " channels; texanim reads images of 1 to 16384x16384 pixels "
                    "(one slice, at least one channel)");
        return -1;
    }
    size_t np = (size_t)spec.width * (size_t)spec.height;
    float *outp = (float *)std::malloc(np * 3 * sizeof(float));
    if (!outp) {
        set_err2(err, errsize, path, oom);
        return -1;
    }
    // Only the channels kept are read (no copy of a many-channel image),
    // straight into place: grey is expanded, alpha and the rest dropped.
    int keep = nc >= 3 ? 3 : 1;
    bool ok;
    try {
        ok = in->read_image(sub, 0, 0, keep, TypeDesc::FLOAT, outp, 3 * sizeof(float));
    } catch (...) {
        std::free(outp);
        throw;
    }
    if (!ok) {
        set_err(err, errsize, std::string(path) + ": " + in->geterror());
        std::free(outp);
        return -1;
    }
    if (keep == 1)
        for (size_t i = 0; i < np; i++)
            outp[3 * i + 1] = outp[3 * i + 2] = outp[3 * i];
    *w = spec.width;
    *h = spec.height;
    *rgb = outp;
    return 0;
}

} // namespace

extern "C" int tai_write(const char *path, int w, int h, const float *rgb, int depth, int srgb,
                         char *err, size_t errsize)
{
    if (!path || !rgb || w < 1 || h < 1) {
        set_err(err, errsize, "invalid image arguments");
        return -1;
    }
    return guarded(path, err, errsize,
                   [&] { return write_body(path, w, h, rgb, depth, srgb, err, errsize); });
}

extern "C" int tai_write_gif(const char *path, int w, int h, int n, const float *const *frames,
                             double fps, char *err, size_t errsize)
{
    if (!path || !frames || w < 1 || h < 1 || n < 1 || !(fps > 0 && fps <= 100)) {
        set_err(err, errsize, "invalid GIF arguments");
        return -1;
    }
    return guarded(path, err, errsize,
                   [&] { return write_gif_body(path, w, h, n, frames, fps, err, errsize); });
}

extern "C" int tai_read(const char *path, int sub, int *w, int *h, float **rgb, int *nsub,
                        char *err, size_t errsize)
{
    if (!path || !w || !h || !rgb) {
        set_err(err, errsize, "invalid image arguments");
        return -1;
    }
    *rgb = nullptr;
    return guarded(path, err, errsize,
                   [&] { return read_body(path, sub, w, h, rgb, nsub, err, errsize); });
}
