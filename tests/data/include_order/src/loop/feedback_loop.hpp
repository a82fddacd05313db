#pragma once
// A back-arrow: the loop reaching up to the command line.
#include "app/commands.hpp"
#include "loop/plant.hpp"
