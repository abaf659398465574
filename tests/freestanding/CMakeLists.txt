# owned by the freestanding test suite
