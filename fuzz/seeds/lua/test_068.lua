return type(params.nan)
