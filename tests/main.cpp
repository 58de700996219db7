// Test runner: seeds OMPL's random number generators once, before any is created, so that every test that
// samples through OMPL is reproducible.
#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

int main(int argc, char **argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    ompl::RNG::setSeed(20210530);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return RUN_ALL_TESTS();
}
