#include "cli/loaded_commands.h"

#include "pipeline/module_loader.h"

namespace sp {

const LoadedCommands& loadedCommands() {
  static const LoadedCommands* table = static_cast<const LoadedCommands*>(
      loadModuleTable("libsp_commands.so", "sp_commands_table", SP_COMMANDS_MODULE, "compares images and runs the experiments"));
  return *table;
}

}  // namespace sp
