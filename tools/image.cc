// image.cc: the OpenImageIO side of tools/image.h (C-callable).
#include "image.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cerrno>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

extern "C" int tai_write(const char *path, int w, int h, const float *rgb, int depth, int srgb,
                         char *err, size_t errsize)
{
    if (!path || !rgb || w < 1 || h < 1) {
        set_err(err, errsize, "invalid image arguments");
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

extern "C" int tai_write_gif(const char *path, int w, int h, int n, const float *const *frames,
                             double fps, char *err, size_t errsize)
{
    if (!path || !frames || w < 1 || h < 1 || n < 1 || !(fps > 0 && fps <= 100)) {
        set_err(err, errsize, "invalid GIF arguments");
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
    Filesystem::IOVecOutput mem;
    if (!out->set_ioproxy(&mem) || !out->open(tmp, n, specs.data())) {
        set_err(err, errsize, std::string(path) + ": " + out->geterror());
        return -1;
    }
    for (int i = 0; i < n; i++) {
        std::vector<float> px = encode(frames[i], (size_t)w * h * 3, true);
        if ((i && !out->open(tmp, specs[(size_t)i], ImageOutput::AppendSubimage)) ||
            !out->write_image(TypeDesc::FLOAT, px.data())) {
            set_err(err, errsize, std::string(path) + ": frame " + std::to_string(i) + ": " +
                                      out->geterror());
            out->close();
            return -1;
        }
    }
    return finish(out, mem, tmp, path, err, errsize);
}

extern "C" int tai_read(const char *path, int sub, int *w, int *h, float **rgb, int *nsub,
                        char *err, size_t errsize)
{
    if (!path || !w || !h || !rgb) {
        set_err(err, errsize, "invalid image arguments");
        return -1;
    }
    *rgb = nullptr;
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
    std::vector<float> px((size_t)spec.width * spec.height * nc);
    if (!in->read_image(sub, 0, 0, nc, TypeDesc::FLOAT, px.data())) {
        set_err(err, errsize, std::string(path) + ": " + in->geterror());
        return -1;
    }
    float *outp = (float *)std::malloc((size_t)spec.width * spec.height * 3 * sizeof(float));
    if (!outp) {
        set_err(err, errsize, "out of memory");
        return -1;
    }
    for (size_t i = 0; i < (size_t)spec.width * spec.height; i++)
        for (int c = 0; c < 3; c++)
            outp[3 * i + c] = px[i * nc + (nc >= 3 ? c : 0)];
    *w = spec.width;
    *h = spec.height;
    *rgb = outp;
    return 0;
}
