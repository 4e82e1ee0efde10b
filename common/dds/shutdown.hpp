#pragma once
// Graceful stop on SIGINT / SIGTERM: handlers set a flag that every wait loop looks at.
namespace tcf::dds {

/// Installs SIGINT and SIGTERM handlers that set the stop flag.
void install_stop_handlers();

/// True once SIGINT or SIGTERM arrived.
bool stop_requested();

}  // namespace tcf::dds
