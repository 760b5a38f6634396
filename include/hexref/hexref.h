// hexref's public API (spec/library.md): link hexref::hexref (find_package(hexref)).
#pragma once
#include "hexref/check.h"
#include "hexref/io.h"
#include "hexref/mesh.h"
#include "hexref/types.h"
#include "hexref/version.h"
