!tag ,
plant: {kind: wiper}
