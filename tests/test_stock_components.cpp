#include "cirrt/spaces/ControlSetup.h"
#include <gtest/gtest.h>
TEST(StockComponents, Placeholder) {}
