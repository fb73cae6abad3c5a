// SPDX-License-Identifier: Apache-2.0
// Finding and loading the imaging module (module_api.h) on first use.
#include "imaging/module_api.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "imaging/error.h"

namespace specula::detail {

namespace {

std::mutex g_mutex;
std::atomic<const ImagingModule*> g_module{nullptr};

// The folder of the shared object holding this function: libspecula_imaging.so's, wherever
// the loader found it (build/lib, or <prefix>/lib once installed).
std::filesystem::path library_dir() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&imaging_module_path), &info) == 0 || !info.dli_fname)
        return {};
    std::error_code ec;
    const std::filesystem::path lib = std::filesystem::absolute(info.dli_fname, ec);
    return ec ? std::filesystem::path() : lib.parent_path();
}

}  // namespace

std::string imaging_module_path() {
    if (const char* env = std::getenv("SPECULA_IMAGING_MODULE"); env && *env) return env;
    return (library_dir() / "specula" / SPECULA_IMAGING_MODULE_FILE).string();
}

bool imaging_module_loaded() {
    return g_module.load(std::memory_order_acquire) != nullptr;
}

const ImagingModule& imaging_module() {
    if (const ImagingModule* m = g_module.load(std::memory_order_acquire)) return *m;
    std::lock_guard<std::mutex> lock(g_mutex);
    if (const ImagingModule* m = g_module.load(std::memory_order_relaxed)) return *m;
    const std::string path = imaging_module_path();
    const auto fail = [&](const std::string& why) {
        return ToolError(
            "cannot load the imaging module " + path +
            " (OpenImageIO and OpenColorIO, needed to read images, write PNG and convert "
            "colours): " +
            why +
            "; expected it in the specula/ folder beside libspecula_imaging.so, as the build "
            "and `cmake --install` place it, or named by $SPECULA_IMAGING_MODULE");
    };
    // RTLD_LOCAL: OIIO's and OCIO's symbols serve the module only; RTLD_NOW: a broken
    // installation fails here, with the loader's message, not at some later first call. Lazy
    // binding would save nothing measurable: of the tree's ~155k relocations only ~13k are
    // calls through the PLT, the rest data and vtables that are bound at load either way.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* err = dlerror();
        throw fail(err ? err : "unknown dlopen error");
    }
    auto entry = reinterpret_cast<ImagingModuleEntry>(dlsym(handle, kImagingModuleEntry));
    if (!entry) {
        dlclose(handle);
        throw fail(std::string("no symbol ") + kImagingModuleEntry +
                   " (a module of another Specula version?)");
    }
    const ImagingModule* m = entry();
    // Never closed: textures, configs and processors made by it live until exit.
    g_module.store(m, std::memory_order_release);
    return *m;
}

}  // namespace specula::detail
