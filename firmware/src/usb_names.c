/* The USB product string the glove enumerates with (Teensyduino's documented override). glove-rehab's
 * serial://auto prefers ports whose product contains "Glove Rehab". */
#include "usb_names.h"

#define PRODUCT_NAME {'G', 'l', 'o', 'v', 'e', ' ', 'R', 'e', 'h', 'a', 'b', ' ', 'I', 'M', 'U', ' ', 'g', 'l', 'o', 'v', 'e'}
#define PRODUCT_NAME_LEN 21

struct usb_string_descriptor_struct usb_string_product_name = {2 + PRODUCT_NAME_LEN * 2, 3, PRODUCT_NAME};
