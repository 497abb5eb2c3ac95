"""What wraps every request: the response cache, the body-size limit and the error answers."""
