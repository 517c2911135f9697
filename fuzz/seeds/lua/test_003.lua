example(5)
