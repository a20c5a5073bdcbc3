// The README's example: size a capture folder as fvp-size does, and print each fruitlet.
#include <fvp/sizing/pipeline.hpp>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const fvp::SizingWorkspace folder(argv[1]);  // tables are written into the folder
  for (const fvp::SizeRow& s : fvp::ensureSizes(folder, fvp::SizingOptions{}))
    std::cout << "fruitlet " << s.fruitlet << ": " << s.size_mm << " mm from " << s.views
              << " views\n";
}
