#pragma once

// Who may watch and who may act on the dashboard. Acting (goals, initial poses, the
// sheriff's start/stop) always needs the token, on loopback too: any web page open in
// the operator's browser can reach 127.0.0.1. The token comes from the config, else
// from $CAIRN_DASHBOARD_TOKEN (scripts/run.sh makes one and prints the URL once), else
// it is generated and written to a file only its owner can read; it is never logged.
// On loopback the live view is open to the machine's own browsers (Host names are
// checked against DNS rebinding); bound beyond loopback, the view needs the token too.

#include <string>
#include <vector>

#include "web/web_server.h"

namespace cairn::dashboard {

struct DashboardOptions;

bool isLoopback(const std::string& address);
std::string randomToken();

struct Access {
  std::string token;
  std::string token_source;  // "config", "environment" or the file it was written to
  web::WebServerOptions web;
};

// The web server's access settings and the token for these options; `token_env` is
// $CAIRN_DASHBOARD_TOKEN (or "").
Access resolveAccess(const DashboardOptions& options, const std::string& token_env);

// Writes the token readable by its owner only (0600); throws std::runtime_error.
void writeTokenFile(const std::string& path, const std::string& token);

}  // namespace cairn::dashboard
