// Cooperative interruption: SIGINT/SIGTERM set a flag that long loops poll.
#pragma once

namespace sp {

// Installs handlers for SIGINT and SIGTERM that request a stop (a second signal exits at once).
void installInterruptHandlers();
// True once a stop was requested.
bool interruptRequested();
// Requests a stop (used by handlers and tests).
void requestInterrupt();
// Clears the request (tests).
void clearInterrupt();

}  // namespace sp
