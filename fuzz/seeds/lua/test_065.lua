return math.type(params.k)
