# owned by the bench test suite
