#include "app/write_gif.h"

#ifdef ACCELSCOPE_HAVE_GIF

#include <gif_lib.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

namespace accelscope {

namespace {

std::string gif_error(int code) {
    const char* s = GifErrorString(code);
    return s ? s : "giflib error " + std::to_string(code);
}

}  // namespace

std::string write_gif(const std::string& path, const std::vector<Image>& frames, int delay_cs) {
    if (frames.empty()) return path + ": no frames to write";
    const uint32_t w = frames[0].width, h = frames[0].height;
    for (const Image& f : frames)
        if (f.width != w || f.height != h)
            return path + ": frames of different sizes (" + std::to_string(f.width) + " x " +
                   std::to_string(f.height) + " against " + std::to_string(w) + " x " +
                   std::to_string(h) + ")";
    const std::string part = path + ".part-" + std::to_string(getpid());
    int err = 0;
    GifFileType* gif = EGifOpenFileName(part.c_str(), false, &err);
    if (!gif) return path + ": " + gif_error(err);
    const auto fail = [&](const std::string& what) {
        int close_err = 0;
        EGifCloseFile(gif, &close_err);
        std::filesystem::remove(part);
        return path + ": " + what;
    };
    EGifSetGifVersion(gif, true);
    if (EGifPutScreenDesc(gif, int(w), int(h), 8, 0, nullptr) == GIF_ERROR)
        return fail(gif_error(gif->Error));
    // The NETSCAPE2.0 application block: loop for ever.
    const unsigned char loop[] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
        EGifPutExtensionBlock(gif, 3, loop) == GIF_ERROR ||
        EGifPutExtensionTrailer(gif) == GIF_ERROR)
        return fail(gif_error(gif->Error));
    const size_t n = size_t(w) * h;
    std::vector<GifByteType> r(n), g(n), b(n), index(n);
    for (const Image& f : frames) {
        for (size_t i = 0; i < n; ++i) {
            r[i] = f.pixels[i].r;
            g[i] = f.pixels[i].g;
            b[i] = f.pixels[i].b;
        }
        int colours = 256;
        ColorMapObject* map = GifMakeMapObject(256, nullptr);
        if (!map) return fail("out of memory for a colour map");
        if (GifQuantizeBuffer(w, h, &colours, r.data(), g.data(), b.data(), index.data(),
                              map->Colors) == GIF_ERROR) {
            GifFreeMapObject(map);
            return fail("colour quantisation failed");
        }
        GraphicsControlBlock gcb;
        gcb.DisposalMode = DISPOSE_DO_NOT;
        gcb.UserInputFlag = false;
        gcb.DelayTime = delay_cs;
        gcb.TransparentColor = NO_TRANSPARENT_COLOR;
        GifByteType ext[4];
        EGifGCBToExtension(&gcb, ext);
        const bool ok = EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, ext) != GIF_ERROR &&
                        EGifPutImageDesc(gif, 0, 0, int(w), int(h), false, map) != GIF_ERROR;
        GifFreeMapObject(map);
        if (!ok) return fail(gif_error(gif->Error));
        for (uint32_t y = 0; y < h; ++y)
            if (EGifPutLine(gif, index.data() + size_t(y) * w, int(w)) == GIF_ERROR)
                return fail(gif_error(gif->Error));
    }
    if (EGifCloseFile(gif, &err) == GIF_ERROR) {
        std::filesystem::remove(part);
        return path + ": " + gif_error(err);
    }
    std::error_code ec;
    namespace fs = std::filesystem;  // giflib creates it 0600: readable as a PNG is
    fs::permissions(part,
                    fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                        fs::perms::others_read,
                    ec);
    fs::rename(part, path, ec);
    if (ec) {
        std::filesystem::remove(part);
        return path + ": " + ec.message();
    }
    return {};
}

}  // namespace accelscope

#else  // built without giflib

namespace accelscope {

std::string write_gif(const std::string& path, const std::vector<Image>&, int) {
    return path +
           ": this build has no GIF writer (giflib, libgif-dev, was not found when it was "
           "built); export to a folder for numbered PNGs";
}

}  // namespace accelscope

#endif
