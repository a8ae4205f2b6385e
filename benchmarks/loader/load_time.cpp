// Times LoadWorkspace in-process (no process start, no planning): the
// median of N loads of each file given. README.md, "Loading a large
// workspace". The first load of the first file is also measured for
// memory: the model's own size (malloc's bytes in use while the loaded
// Workspace lives, less those before: the text and the parser's tree are
// freed by then), and the rise of the peak resident set during that load
// (getrusage's ru_maxrss less the resident set before), against the bound
// of issue 14 item 16: 4 times the file's size plus the model.
//
//   tenon_load_time N FILE...

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "tenon/workspace/loader.hpp"

namespace {

long ResidentKb() {
  long size = 0, resident = 0;
  std::ifstream("/proc/self/statm") >> size >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

long PeakResidentKb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

void Memory(const char* file) {
  const long file_kb = static_cast<long>(std::filesystem::file_size(file) / 1024);
  const long resident_before = ResidentKb();
  const auto heap_before = mallinfo2().uordblks + mallinfo2().hblkhd;  // small chunks and mmapped ones
  const tenon::Workspace ws = tenon::LoadWorkspace(file);
  const long model_kb = static_cast<long>((mallinfo2().uordblks + mallinfo2().hblkhd - heap_before) / 1024);
  const long rise_kb = PeakResidentKb() - resident_before;
  const long bound_kb = 4 * file_kb + model_kb;
  std::cout << file << ": file " << file_kb << " KB, model " << model_kb << " KB, peak resident rise during the load "
            << rise_kb << " KB, bound 4 x file + model = " << bound_kb << " KB: " << (rise_kb <= bound_kb ? "within" : "OVER")
            << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: tenon_load_time N FILE...\n";
    return 2;
  }
  const int n = std::max(1, std::atoi(argv[1]));
  Memory(argv[2]);  // first, while the process's heap is fresh
  for (int f = 2; f < argc; ++f) {
    std::vector<double> ms;
    std::size_t features = 0;
    for (int i = 0; i < n; ++i) {
      const auto start = std::chrono::steady_clock::now();
      const tenon::Workspace ws = tenon::LoadWorkspace(argv[f]);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      features = 0;
      for (const tenon::Object& o : ws.objects) features += o.features.size();
    }
    std::sort(ms.begin(), ms.end());
    std::cout << argv[f] << ": median " << ms[ms.size() / 2] << " ms, min " << ms.front() << " ms over " << n
              << " loads (" << features << " features)\n";
  }
  return 0;
}
