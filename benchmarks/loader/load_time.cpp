// Times LoadWorkspace in-process (no process start, no planning): the
// median of N loads of each file given. README.md, "Loading a large
// workspace".
//
//   tenon_load_time N FILE...

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "tenon/workspace/loader.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: tenon_load_time N FILE...\n";
    return 2;
  }
  const int n = std::max(1, std::atoi(argv[1]));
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
