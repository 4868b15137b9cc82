// The peak resident memory of the running process, for the cut_graph program's report.

#ifndef SMCG_TOOLS_PEAK_MEMORY_H
#define SMCG_TOOLS_PEAK_MEMORY_H

#include <cstddef>
#include <cstdio>
#include <cstring>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#endif

namespace cut_graph_tool {

/// The largest resident set size the process has had so far, in bytes: `VmHWM` of
/// /proc/self/status on Linux (the high-water mark of this program image), else the
/// `ru_maxrss` of getrusage (kilobytes on Linux, bytes on macOS). 0 where neither is available.
inline std::size_t peak_resident_bytes()
{
  if(std::FILE* status = std::fopen("/proc/self/status", "r"))
  {
    char line[256];
    std::size_t kilobytes = 0;
    bool found = false;
    while(!found && std::fgets(line, sizeof(line), status))
      found = std::strncmp(line, "VmHWM:", 6) == 0 && std::sscanf(line + 6, "%zu", &kilobytes) == 1;
    std::fclose(status);
    if(found) return kilobytes * 1024;
  }
#if defined(__unix__) || defined(__APPLE__)
  struct rusage usage;
  if(getrusage(RUSAGE_SELF, &usage) == 0)
  {
#if defined(__APPLE__)
    return static_cast<std::size_t>(usage.ru_maxrss);
#else
    return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
#endif
  }
#endif
  return 0;
}

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_PEAK_MEMORY_H
