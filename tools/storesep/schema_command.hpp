#pragma once
// `storesep schema results|exit-codes [--json|--markdown]`: the tables other tools derive from
// (result fields and history channels of the results files, exit codes), printed from the one
// place each is defined. results_schema/check_results_file.py reads `schema results --json`;
// tests compare results_schema/hdf5_layout.md and README.md with the `--markdown` forms.

#include <iosfwd>
#include <string>

namespace storesep::cli {

struct SchemaRequest {
  std::string table;      ///< "results" or "exit-codes"
  bool json = false;
  bool markdown = false;
};

int RunSchema(const SchemaRequest& request, std::ostream& out, std::ostream& err);

}  // namespace storesep::cli
