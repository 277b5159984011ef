#include <catch2/catch.hpp>
#include "remesh_support.hpp"
