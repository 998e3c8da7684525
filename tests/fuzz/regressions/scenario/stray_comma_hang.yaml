 ,t[ rcurp
