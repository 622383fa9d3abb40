# genu_hardware_tests: the worker, its channels, clocks, statistics and backends (label: hardware).
genu_add_test_suite(genu_hardware_tests hardware . LIBRARIES genu_hardware)
