#pragma once
// The plugin ABI: what a plugin library exports and how the host checks it before use.
//
// A plugin is a MODULE library (built with mthrl_add_plugin) whose one source file ends with
//
//   MTHRL_PLUGIN(describe)
//
// where `describe` returns the plugin's PluginDescriptor. The macro exports a Boost.DLL alias,
// `mthrl_plugin`, pointing at a PluginEntry. The entry starts with a Handshake whose layout never
// changes, so the host can read it from any plugin, even one built against another SDK, and refuse
// with a precise reason before touching anything else:
//   - the ABI version of this header;
//   - the compiler's C++ ABI (__GXX_ABI_VERSION, the std::string ABI) and name;
//   - EIGEN_MAX_ALIGN_BYTES;
//   - sizeof/alignof of the types that cross the boundary (std::string, std::vector, Settings,
//   ...);
//   - a hash of the SDK's public headers (core/include/mthrl), computed at build time: a plugin
//     built against other headers (older rl/ classes, say) is refused even when the layouts
//     above happen to agree.
// All are evaluated inside the plugin's translation unit by the macro, so they describe how the
// plugin was really compiled.

#include <Eigen/Core>
#include <boost/dll/alias.hpp>
#include <concepts>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mthrl/config/key_spec.hpp"
#include "mthrl/config/key_table.hpp"
#include "mthrl/config/settings.hpp"
#include "mthrl/export.hpp"

namespace mthrl {

// Bumped whenever anything a plugin sees changes layout or meaning. 2: Env gained
// save_state/load_state (new virtual functions change its vtable). 3: Guidance builds into the
// caller's objects (action_space_into, build_into) and gained update_and_encode. 4: one Bounds
// type (EnvSpec::action, HighActionSpace::Option::params), Guidance::inverse_into, the capability
// interfaces beside policy.hpp (TargetPolicy, ActionValueQuery new), PolicyOutput::mean_params,
// VehicleState's accelerations, the Safety contract, state saved through visit_state, key tables
// bound to options structs, and the handshake's SDK header hash.
inline constexpr std::uint32_t kAbiVersion = 4;
inline constexpr std::uint32_t kHandshakeMagic = 0x4d54484c;  // "MTHL"

enum class PluginKind : std::uint32_t { kEnv = 0, kPolicy = 1, kGuidance = 2, kSafety = 3 };

// "env", "policy", "guidance", "safety".
MTHRL_API const char* to_string(PluginKind kind);

// Base of every object a plugin makes. Its virtual destructor lives in libmthrl_core, so the type
// information of every interface is shared by the host and all plugins (RTLD_LOCAL is safe).
class MTHRL_API PluginObject {
 public:
  virtual ~PluginObject();
};

// An extra host sub-command a plugin contributes (e.g. `mthrl highway-replay`). `run` receives the
// arguments after the command name and returns the process exit status; it reports bad usage by
// throwing std::runtime_error (printed as one line, exit status 2).
struct PluginCommand {
  std::string name;
  std::string summary;
  std::function<int(const std::vector<std::string>& args)> run;
};

using PluginFactory = std::function<std::unique_ptr<PluginObject>(const Settings& settings)>;

struct PluginDescriptor {
  PluginKind kind = PluginKind::kEnv;
  std::string name{};     // unique per kind; what a config's `plugin:` names
  std::string version{};  // the plugin's own version, e.g. "1.0.0"
  std::string summary{};  // one line for `mthrl plugins`
  std::vector<KeySpec> keys{};
  PluginFactory create{};  // receives validated settings; throws ConfigError for semantic errors
  std::vector<PluginCommand> commands{};
};

// The factory of a plugin whose object is made from its options alone:
// std::make_unique<Object>(keys.read(settings)). `keys` must outlive the factory, as the
// function-local static table of a plugin's keys() does.
template <class Object, class Options>
requires std::derived_from<Object, PluginObject> && std::constructible_from<Object, Options>
    PluginFactory make_factory(const KeyTable<Options>& keys) {
  return [&keys](const Settings& settings) -> std::unique_ptr<PluginObject> {
    return std::make_unique<Object>(keys.read(settings));
  };
}

// The size and alignment of one type as the plugin's compiler saw it.
struct TypeLayout {
  const char* name;
  std::uint32_t size;
  std::uint32_t align;
};

inline constexpr int kLayoutCount = 6;

namespace detail {
// The hash of the SDK's public headers this binary was compiled against; defined in a source
// generated at build time (cmake/sdk_headers_hash.cmake) that every binary links a hidden copy of.
extern const std::uint64_t kSdkHeadersHash;
}  // namespace detail

// Frozen layout: never reorder or change these fields, only append after `layouts` in a new ABI
// (the host reads the appended fields only once abi_version matches).
struct Handshake {
  std::uint32_t magic;
  std::uint32_t abi_version;
  std::uint32_t gxx_abi_version;
  std::uint32_t cxx11_string_abi;
  std::uint32_t eigen_max_align_bytes;
  const char* compiler;
  TypeLayout layouts[kLayoutCount];
  std::uint64_t sdk_headers_hash;  // since ABI 4
};

struct PluginEntry {
  Handshake handshake;
  const PluginDescriptor& (*describe)();
};

// The handshake of the current translation unit. Inline and constexpr-built so that it reflects
// the flags of whoever includes it: the host's copy (built in libmthrl_core) and a plugin's copy
// are compared field by field.
#define MTHRL_STRINGIFY_IMPL(x) #x
#define MTHRL_STRINGIFY(x) MTHRL_STRINGIFY_IMPL(x)
#define MTHRL_LAYOUT(T) \
  ::mthrl::TypeLayout { #T, sizeof(T), alignof(T) }
#define MTHRL_HANDSHAKE                                                                        \
  ::mthrl::Handshake {                                                                         \
    ::mthrl::kHandshakeMagic, ::mthrl::kAbiVersion, __GXX_ABI_VERSION, _GLIBCXX_USE_CXX11_ABI, \
        EIGEN_MAX_ALIGN_BYTES, "GCC " __VERSION__,                                             \
        {MTHRL_LAYOUT(std::string),                                                            \
         MTHRL_LAYOUT(std::vector<double>),                                                    \
         MTHRL_LAYOUT(std::function<void()>),                                                  \
         MTHRL_LAYOUT(::mthrl::Settings),                                                      \
         MTHRL_LAYOUT(::mthrl::PluginDescriptor),                                              \
         MTHRL_LAYOUT(Eigen::Vector4d)},                                                       \
        ::mthrl::detail::kSdkHeadersHash                                                       \
  }

// The host's handshake, compiled into libmthrl_core with the shared flags.
MTHRL_API const Handshake& host_handshake();

}  // namespace mthrl

// Exports the plugin entry. `describe` is a function `const mthrl::PluginDescriptor& describe()`.
#define MTHRL_PLUGIN(describe)                                   \
  namespace mthrl_plugin_detail {                                \
  const ::mthrl::PluginEntry kEntry{MTHRL_HANDSHAKE, &describe}; \
  const ::mthrl::PluginEntry* entry() { return &kEntry; }        \
  }                                                              \
  BOOST_DLL_ALIAS(mthrl_plugin_detail::entry, mthrl_plugin)
