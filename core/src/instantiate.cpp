#include "auv/core/scalar.hpp"
