#include "cli/loaded_commands.h"

#include "pipeline/module_loader.h"

namespace sp {

const LoadedCommands& loadedCommands() {
#ifdef SP_COMMANDS_MODULE
  const char* fallback = SP_COMMANDS_MODULE;
#else
  const char* fallback = "";
#endif
  static const LoadedCommands* table = static_cast<const LoadedCommands*>(
      loadModuleTable("libsp_commands.so", "sp_commands_table", fallback, "compares images and runs the experiments"));
  return *table;
}

}  // namespace sp
