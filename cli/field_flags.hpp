// The modules know nothing of the command line: an error names the options field it rejects
// ("FitOptions.bootstrap = -1 is invalid", "RunSiloOptions.resume DIR: not a directory"), and
// the command line, which knows which flag sets each field, names the flag instead before it
// prints the message. One table for every command (docs/architecture.md).
#pragma once

#include <string>
#include <string_view>

namespace anomdiff::cli {

// `message` with every options field of the table replaced by the flag that sets it.
[[nodiscard]] std::string with_flag_names(std::string_view message);

}  // namespace anomdiff::cli
