ugv: 3
