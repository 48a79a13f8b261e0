#pragma once
// Symbol visibility for libmthrl_core. Everything is compiled with -fvisibility=hidden; the public
// SDK marks what the host and plugins may call with MTHRL_API.
#define MTHRL_API __attribute__((visibility("default")))
