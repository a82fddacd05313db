#include "app/commands.hpp"
#include "loop/feedback_loop.hpp"
