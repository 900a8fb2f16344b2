// The launcher's environment variables (app/launcher_environment.h).
#include "app/launcher_environment.h"

#include <cstdlib>
#include <string>

namespace isolux {

namespace {

// The variable's value as a non-negative int, or nullopt if unset or not
// one.
std::optional<int> intVariable(const char* name) {
  const char* text = std::getenv(name);
  if (!text || !*text) return std::nullopt;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > 1000000000) return std::nullopt;
  return static_cast<int>(value);
}

}  // namespace

LauncherEnvironment launcherEnvironment() {
  LauncherEnvironment env;
  if (const std::optional<int> size = intVariable("OMPI_COMM_WORLD_SIZE")) {
    env = {true, size, intVariable("OMPI_COMM_WORLD_RANK")};
  } else if (const std::optional<int> pmiSize = intVariable("PMI_SIZE")) {
    env = {true, pmiSize, intVariable("PMI_RANK")};
  } else if (std::getenv("PMIX_RANK")) {
    env = {true, intVariable("SLURM_STEP_NUM_TASKS"), intVariable("PMIX_RANK")};
  }
  return env;
}

bool isLauncherVariable(std::string_view entry) {
  return entry.starts_with("OMPI_") || entry.starts_with("PMIX_") || entry.starts_with("PMI_");
}

}  // namespace isolux
