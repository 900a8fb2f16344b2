// Loaded with LD_PRELOAD into the `isolux` executable by the batch lock
// tests: flock() fails as it does on a file system without locks (some NFS
// and parallel cluster mounts), with the errno named by
// ISOLUX_TEST_FLOCK_ERRNO (ENOLCK, ENOSYS or EOPNOTSUPP; default ENOLCK).
// isolux's own code is not changed for the test: the real executable meets
// the failure where it would on such a mount.
#include <cerrno>
#include <cstdlib>
#include <cstring>

extern "C" int flock(int, int) {
  const char* name = std::getenv("ISOLUX_TEST_FLOCK_ERRNO");
  errno = ENOLCK;
  if (name && std::strcmp(name, "ENOSYS") == 0) errno = ENOSYS;
  if (name && std::strcmp(name, "EOPNOTSUPP") == 0) errno = EOPNOTSUPP;
  return -1;
}
