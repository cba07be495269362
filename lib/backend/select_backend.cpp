#include "backend/backend.hpp"

namespace vitrail {

// The one place where the back end is chosen.  The GL pass (OSMesa) is the subject of its
// own issue; until it lands, `gl` is refused with that reason and `auto` runs the CPU and
// says so.
Result<BackendChoice> select_backend(const std::string& choice, int threads) {
  if (choice == "gl")
    return Error::usage("--backend", "gl is not available yet in this version of vitrail "
                                     "(use --backend cpu or auto)");
  if (choice != "auto" && choice != "cpu")
    return Error::usage("--backend", "unknown back end '" + choice + "'");
  BackendChoice c;
  c.backend = make_cpu_backend(threads);
  if (choice == "auto") c.note = "the GL back end is not available yet; running on the CPU";
  return c;
}

} // namespace vitrail
