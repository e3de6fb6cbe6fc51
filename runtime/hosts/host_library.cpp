#include "runtime/hosts/host_library.h"

#include <dlfcn.h>

namespace sbrt {

HostLibrary::HostLibrary(std::initializer_list<const char*> names) {
  for (const char* name : names) {
    handle_ = ::dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (handle_ != nullptr) return;
    const char* why = ::dlerror();
    if (!error_.empty()) error_ += "; ";
    error_ += why != nullptr ? why : std::string("cannot open ") + name;
  }
}

void* HostLibrary::symbol(const char* name) {
  if (handle_ == nullptr) return nullptr;
  void* fn = ::dlsym(handle_, name);
  if (fn == nullptr && error_.empty()) error_ = std::string("missing symbol ") + name;
  return fn;
}

}  // namespace sbrt
