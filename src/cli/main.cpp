#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--version") == 0) {
    std::printf("hexref %s\n", HEXREF_VERSION);
    return 0;
  }
  std::printf("usage: hexref <info|mesh|check|tet2hex> ...\n");
  return 2;
}
