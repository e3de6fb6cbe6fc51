// Mesa's libOSMesa and libEGL, opened with dlopen the first time a host is created instead of
// being linked. Both pull in libLLVM, whose relocations and static constructors slow the start
// of every process, even one that only bakes or restores a cache hit and never draws
// (`shaderbake --version`, bench/results/cache.md). The hosts resolve the few entry points
// they call by name and type them with the system headers' own prototypes (decltype), so a
// mismatch is a compile error.
#ifndef SHADERBAKE_RUNTIME_HOSTS_HOST_LIBRARY_H_
#define SHADERBAKE_RUNTIME_HOSTS_HOST_LIBRARY_H_

#include <initializer_list>
#include <string>

namespace sbrt {

// A shared library opened once for the life of the process (never closed: Mesa's drivers do
// not survive being unloaded), or the reason it could not be.
class HostLibrary {
 public:
  // Tries each file name in turn (the SONAME first).
  HostLibrary(std::initializer_list<const char*> names);
  bool loaded() const { return handle_ != nullptr; }
  const std::string& error() const { return error_; }

  // Sets *fn to the symbol `name`; on failure records why and leaves *fn null. Returns *fn != 0.
  template <typename Fn>
  bool resolve(const char* name, Fn* fn) {
    *fn = reinterpret_cast<Fn>(symbol(name));
    return *fn != nullptr;
  }

 private:
  void* symbol(const char* name);
  void* handle_ = nullptr;
  std::string error_;
};

}  // namespace sbrt

// Resolves the entry point `fn` of `library` into the member of the same name of `api`.
#define SB_HOST_RESOLVE(library, api, fn) (library).resolve(#fn, &(api).fn)

#endif  // SHADERBAKE_RUNTIME_HOSTS_HOST_LIBRARY_H_
