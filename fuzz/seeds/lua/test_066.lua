return params.tiny * 1000
